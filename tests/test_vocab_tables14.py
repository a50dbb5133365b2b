"""kitchen_planner/vocab_tables.py: every vocabulary table family is read by one reader, which refuses a malformed
table (a missing or extra column in a row, a wrong header, a file that is not UTF-8) with E202 naming the file, the
line and the column.  Each family's reader is given a malformed copy of one of its real tables."""

from __future__ import annotations

import importlib
import importlib.util
import sys
from pathlib import Path

import pytest

from kitchen_planner.errors import VocabularyError
from kitchen_planner.paths import REPOSITORY_ROOT
from kitchen_planner.types import CodeType
from kitchen_planner.vocab_tables import TABLE_ERROR, read_table

VOCAB = REPOSITORY_ROOT / "vocab"


def _tool(name: str):
    spec = importlib.util.spec_from_file_location(name, REPOSITORY_ROOT / "tools" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module  # dataclasses look their module up while the class is made
    spec.loader.exec_module(module)
    return module


def _phrases(path: Path):
    from kitchen_planner.analysis.phrases import TABLE_MEANINGS, _read_table

    return _read_table(path, TABLE_MEANINGS[path.stem])


def _reader_headings(path: Path):
    from kitchen_planner.analysis.phrases import _read_table

    return _read_table(path, ("ingredients", "steps", "after"))


def _planning(path: Path):
    from kitchen_planner.planning.objects import PLANNING_TABLES, _read_planning_table

    return _read_planning_table(str(path), PLANNING_TABLES[path.name])


def _code_table(path: Path):
    from kitchen_planner.analysis.vocabulary import _load_table

    return _load_table(path, CodeType(path.stem))


def _heads(path: Path):
    from kitchen_planner.analysis.inference import read_heads

    return read_heads(path)


def _module_table(module_name: str, attribute: str, loader_name: str):
    """The reader of a module's one table: its path ``attribute`` pointed at the copy, its cached loader rerun."""
    def read(path: Path, monkeypatch):
        module = importlib.import_module(module_name)
        loader = getattr(module, loader_name)
        monkeypatch.setattr(module, attribute, path)
        loader.cache_clear()
        try:
            return loader()
        finally:
            loader.cache_clear()
    return read


_registers = _module_table("kitchen_planner.analysis.registers", "REGISTER_TABLE", "register_rows")
_old_kanji = _module_table("kitchen_planner.analysis.variants", "OLD_KANJI_TABLE", "old_kanji")


def _curated(path: Path):
    return _tool("build_vocab").read_curated(path)


def _rules(path: Path):
    return _tool("build_vocab").read_rules(path)


def _checklist(path: Path):
    return _tool("lexicon_coverage").read_checklist(path)


#: (a real table, the reader of its family, the fewest cells a row may have when fewer than its columns)
FAMILIES = [
    ("phrases/comments.tsv", _phrases, None),
    ("reader/section_headings.tsv", _reader_headings, None),
    ("planning/lids.tsv", _planning, None),
    ("planning/loaded_appliances.tsv", _planning, None),
    ("E.tsv", _code_table, 3),
    ("V.tsv", _code_table, 3),
    ("sources/heads.tsv", _heads, None),
    ("variants/registers.tsv", _registers, None),
    ("variants/old_kanji.tsv", _old_kanji, None),
    ("sources/A_curated.tsv", _curated, None),
    ("sources/mext_rules.tsv", _rules, None),
    ("sources/coverage_checklist.tsv", _checklist, None),
]


def _layout(text: str) -> tuple[list[str], int, int]:
    """The lines of a table, the index of its header line and of its first row."""
    lines = text.split("\n")
    table = [i for i, line in enumerate(lines) if line.strip() and not line.lstrip().startswith("#")]
    return lines, table[0], table[1]


def _read(reader, path: Path, monkeypatch):
    return reader(path, monkeypatch) if reader in (_registers, _old_kanji) else reader(path)


def _copy(tmp_path: Path, table: str, text: str | bytes) -> Path:
    path = tmp_path / table
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(text if isinstance(text, bytes) else text.encode("utf-8"))
    return path


def _refused(reader, path, monkeypatch, line: int) -> str:
    with pytest.raises(VocabularyError) as raised:
        _read(reader, path, monkeypatch)
    message = str(raised.value)
    assert raised.value.code == TABLE_ERROR == "E202", message
    assert raised.value.path == str(path) and raised.value.line == line, message
    assert f"{path}:{line}: " in message, message
    return message


@pytest.mark.parametrize("table, reader, least", FAMILIES, ids=[family[0] for family in FAMILIES])
def test_the_real_table_is_read(table, reader, least, monkeypatch):
    assert _read(reader, VOCAB / table, monkeypatch)


def _missing(cells: list[str], columns: list[str], least: int | None) -> tuple[list[str], str]:
    """The row cut to one cell fewer than it needs, and what the error must say."""
    kept = (least or len(columns)) - 1
    return cells[:kept], f"column {kept + 1} ({columns[kept]}) is missing"


def _extra(cells: list[str], columns: list[str], least: int | None) -> tuple[list[str], str]:
    """The row with every column and one cell more, and what the error must say."""
    return cells + [""] * (len(columns) - len(cells)) + ["surplus"], f"column {len(columns) + 1} ('surplus') is extra"


@pytest.mark.parametrize("malformed", [_missing, _extra])
@pytest.mark.parametrize("table, reader, least", FAMILIES, ids=[family[0] for family in FAMILIES])
def test_a_row_missing_a_column_or_with_an_extra_one_names_file_line_and_column(tmp_path, table, reader, least,
                                                                                 malformed, monkeypatch):
    lines, header, first = _layout((VOCAB / table).read_text(encoding="utf-8"))
    cells, said = malformed(lines[first].split("\t"), lines[header].split("\t"), least)
    lines[first] = "\t".join(cells)
    assert said in _refused(reader, _copy(tmp_path, table, "\n".join(lines)), monkeypatch, first + 1)


@pytest.mark.parametrize("table, reader, least", FAMILIES, ids=[family[0] for family in FAMILIES])
def test_a_wrong_header_names_file_line_and_column(tmp_path, table, reader, least, monkeypatch):
    lines, header, _ = _layout((VOCAB / table).read_text(encoding="utf-8"))
    columns = lines[header].split("\t")
    lines[header] = "\t".join(columns[:1] + ["misspelt"] + columns[2:])
    message = _refused(reader, _copy(tmp_path, table, "\n".join(lines)), monkeypatch, header + 1)
    assert f"column 2 of the header is 'misspelt', not {columns[1]!r}" in message


@pytest.mark.parametrize("table, reader, least", FAMILIES, ids=[family[0] for family in FAMILIES])
def test_a_row_not_in_utf8_names_file_and_line(tmp_path, table, reader, least, monkeypatch):
    """A row saved in Shift_JIS (an editor's default on Japanese Windows) in an otherwise UTF-8 table."""
    text = (VOCAB / table).read_text(encoding="utf-8")
    lines, _, first = _layout(text)
    row = next(i for i in range(first, len(lines)) if not lines[i].isascii() and lines[i].strip())
    data = "\n".join(lines[:row]).encode("utf-8") + b"\n" + lines[row].encode("shift_jis", errors="replace")
    message = _refused(reader, _copy(tmp_path, table, data + b"\n"), monkeypatch, row + 1)
    assert "not UTF-8" in message and "column" in message


def test_a_byte_order_mark_is_skipped_and_the_rows_are_those_of_the_plain_file(tmp_path):
    """A table saved by a spreadsheet with a BOM reads as the same rows on the same lines."""
    original = VOCAB / "planning" / "lids.tsv"
    copy = _copy(tmp_path, "planning/lids.tsv", b"\xef\xbb\xbf" + original.read_bytes())
    assert _planning(copy) == _planning(original)
    assert read_table(copy, ("container", "lid", "example", "source")).rows == \
        read_table(original, ("container", "lid", "example", "source")).rows


def test_comments_blank_lines_short_rows_and_alternative_headers(tmp_path):
    """Comments may be indented; a row may leave off trailing cells down to ``least``; ``also`` names another
    accepted header, which the table then reports."""
    path = _copy(tmp_path, "t.tsv", "# about the table\n\n  # an indented comment\nid\tword\n1\t 塩 \n\n2\n")
    table = read_table(path, ("id", "word", "note"), also=(("id", "word"),), least=1)
    assert table.header == ("id", "word")
    assert [(row.line, row.cells) for row in table.rows] == [(5, ("1", "塩")), (7, ("2", ""))]
    with pytest.raises(VocabularyError, match=r"t.tsv:4: the header lacks column 3 \(note\)"):
        read_table(path, ("id", "word", "note"))


def test_a_table_without_a_header_or_file_is_refused(tmp_path):
    empty = _copy(tmp_path, "empty.tsv", "# only a comment\n\n")
    with pytest.raises(VocabularyError, match=r"\[E202\] .*empty.tsv: the table has no header line"):
        read_table(empty, ("id", "word"))
    with pytest.raises(VocabularyError, match=r"\[E202\] .*absent.tsv: cannot read the table"):
        read_table(tmp_path / "absent.tsv", ("id", "word"))
