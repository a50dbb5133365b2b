"""The one reader of the vocabulary's tab-separated tables (vocab/*.tsv, vocab/*/*.tsv).

A table is UTF-8 text; a leading byte-order mark is skipped.  Blank lines and lines whose first non-blank
character is ``#`` are comments.  The first other line is the header (the column names, tab-separated), every
later line a row of tab-separated cells, each stripped of surrounding white space.  A file that cannot be read
or is not UTF-8, a header other than the expected columns, or a row with too few or too many cells is refused
with one code, VocabularyError E202, naming the file, the line and the column.  What a cell may hold is checked
by the table's own reader, with its own code.
"""

from __future__ import annotations

import os
from dataclasses import dataclass

from kitchen_planner.errors import VocabularyError

#: The code of a table that cannot be read as one: unreadable, not UTF-8, wrong header, wrong number of cells.
TABLE_ERROR = "E202"

_BOM = "\ufeff"


@dataclass(frozen=True)
class TableRow:
    """One row: its 1-based line number in the file, its stripped cells (one per column) and the line as written."""

    line: int
    cells: tuple[str, ...]
    text: str


@dataclass(frozen=True)
class Table:
    """A table's rows under the header it was written with (one of the accepted headers)."""

    path: str
    header: tuple[str, ...]
    rows: tuple[TableRow, ...]


def read_table(path: str | os.PathLike, columns: tuple[str, ...], *, also: tuple[tuple[str, ...], ...] = (),
               least: int | None = None) -> Table:
    """The rows of the table at ``path``, whose header must be ``columns`` (or one of the headers ``also``).

    A row has one cell per column; with ``least``, a row may leave off trailing cells down to ``least`` cells,
    which are then empty strings.  Raises VocabularyError E202 naming the file, the line and the column.
    """
    shown = os.fspath(path)
    lines = _lines(shown)
    header: tuple[str, ...] | None = None
    rows: list[TableRow] = []
    for number, line in enumerate(lines, start=1):
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        cells = tuple(cell.strip() for cell in line.split("\t"))
        if header is None:
            header = cells if cells in (columns, *also) else _refuse_header(cells, columns, shown, number)
            continue
        fewest = len(header) if least is None else least
        if not fewest <= len(cells) <= len(header):
            _refuse_row(cells, header, fewest, shown, number)
        rows.append(TableRow(number, cells + ("",) * (len(header) - len(cells)), line))
    if header is None:
        raise VocabularyError(f"the table has no header line (expected {' | '.join(columns)})", path=shown,
                              code=TABLE_ERROR)
    return Table(shown, header, tuple(rows))


def _lines(path: str) -> list[str]:
    """The file's lines, decoded as UTF-8 with a leading byte-order mark dropped."""
    try:
        with open(path, "rb") as stream:
            data = stream.read()
    except OSError as error:
        raise VocabularyError(f"cannot read the table: {error.strerror}", path=path, code=TABLE_ERROR) from None
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as error:
        line = data.count(b"\n", 0, error.start) + 1
        column = error.start - (data.rfind(b"\n", 0, error.start) + 1) + 1
        raise VocabularyError(f"not UTF-8: byte 0x{data[error.start]:02x} at column {column} (byte) of the line; "
                              "save the table as UTF-8", path=path, line=line, code=TABLE_ERROR) from None
    return text.removeprefix(_BOM).splitlines()


def _refuse_header(cells: tuple[str, ...], columns: tuple[str, ...], path: str, number: int):
    expected = " | ".join(columns)
    for index, (found, wanted) in enumerate(zip(cells, columns), start=1):
        if found != wanted:
            raise VocabularyError(f"column {index} of the header is {found!r}, not {wanted!r}; the header must be "
                                  f"{expected} (tab-separated)", path=path, line=number, code=TABLE_ERROR)
    if len(cells) < len(columns):
        raise VocabularyError(f"the header lacks column {len(cells) + 1} ({columns[len(cells)]}); it must be "
                              f"{expected} (tab-separated)", path=path, line=number, code=TABLE_ERROR)
    raise VocabularyError(f"the header has an extra column {len(columns) + 1} ({cells[len(columns)]!r}); it must be "
                          f"{expected} (tab-separated)", path=path, line=number, code=TABLE_ERROR)


def _refuse_row(cells: tuple[str, ...], header: tuple[str, ...], fewest: int, path: str, number: int):
    names = ", ".join(header)
    if len(cells) < fewest:
        raise VocabularyError(f"{len(cells)} cells, expected {len(header)} ({names}): column {len(cells) + 1} "
                              f"({header[len(cells)]}) is missing (separate columns with tabs)", path=path,
                              line=number, code=TABLE_ERROR)
    raise VocabularyError(f"{len(cells)} cells, expected {len(header)} ({names}): column {len(header) + 1} "
                          f"({cells[len(header)]!r}) is extra", path=path, line=number, code=TABLE_ERROR)
