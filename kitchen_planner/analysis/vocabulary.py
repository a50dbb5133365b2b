"""vocab/*.tsv -> Vocabulary: the motion code database (the paper's Tables 1, 2 and 4).

One tab-separated table per code type, ``vocab/<TYPE>.tsv``; ``#`` lines are
comments; the first other line names the columns.  Every table has ``id``,
``word`` and ``variants`` (``|``-separated, ``-`` for none); the other
columns are the type's own (see each file's header).  Loading validates the
tables and raises :class:`VocabularyError` naming file and line:

    E201 unreadable file / missing table      E202 bad header or column count
    E203 duplicate ID                          E204 non-integer ID / empty word
    E205 unknown table (file name not a code type)
    E206 V row without a known operation id, or with unknown depends/when
    E207 C row without a known heat id         E208 bad E/U/T attribute
    E209 the same word in two tables of different types
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field
from pathlib import Path

from kitchen_planner.errors import VocabularyError
from kitchen_planner.paths import default_vocab_dir
from kitchen_planner.analysis.morphology import kanji_in, word_keys
from kitchen_planner.analysis.textnorm import fold_width
from kitchen_planner.types import CodeType, VocabEntry

#: Canonical operation ids (spec/motion-codes.md section 3) and whether the robot has a motion for them.
OPERATIONS: dict[str, bool] = {
    "add": True, "pour": True, "sprinkle": True, "mix": True, "whisk": True, "stir_fry": True, "bake": True,
    "flip": True, "transfer": True, "boil": True, "simmer": True, "parboil": True, "heat": True, "heat_off": True,
    "microwave": False, "steam": True, "deep_fry": False, "rest": True, "marinate": True, "cover": False,
    "drain": False, "skim": False, "cut": False, "trim": False, "wipe": False, "spread": False, "shape": False,
    "peel": False, "grate": False, "crush": False, "knead": False, "wash": False, "crack": False, "wrap": False,
    "season": False, "dissolve": True, "serve": True,
}
#: Heat ids that C codes carry (spec section 3, "Heat levels").
HEAT_IDS = ("high", "medium", "low", "simmer", "off", "heated", "preheat")
S_KINDS = ("manner", "degree", "duration", "temperature", "count")
_WHEN_PREDICATES = ("target", "duration", "object", "object-type", "after", "with")

_COLUMNS: dict[CodeType, tuple[str, ...]] = {
    CodeType.E: ("id", "word", "variants", "model", "base_position", "heat", "grab"),
    CodeType.U: ("id", "word", "variants", "model", "base_position", "heat", "grab"),
    CodeType.T: ("id", "word", "variants", "model", "base_position", "heat", "grab"),
    CodeType.A: ("id", "word", "variants"),
    CodeType.F: ("id", "word", "variants"),
    CodeType.V: ("id", "word", "variants", "operation", "depends", "when", "complements"),
    CodeType.C: ("id", "word", "variants", "heat"),
    CodeType.S: ("id", "word", "variants", "kind", "ops", "seconds"),
}


@functools.lru_cache(maxsize=262144)
def surface_key(text: str) -> str:
    """Width-folded spelling, for matching words across token boundaries.

    Katakana is not folded into hiragana: カラメル and からめる are different words.
    """
    return fold_width(text).replace(" ", "")


@dataclass(frozen=True)
class _TrieNode:
    children: dict = field(default_factory=dict)
    entries: list = field(default_factory=list)


@dataclass(frozen=True, eq=False)
class Vocabulary:
    """The immutable motion code database with a longest-match index over lemma keys."""

    tables: tuple[tuple[CodeType, tuple[VocabEntry, ...]], ...]
    directory: str
    _trie: _TrieNode = field(repr=False, default_factory=_TrieNode)
    _by_surface: dict = field(repr=False, default_factory=dict)
    _by_id: dict = field(repr=False, default_factory=dict)
    max_tokens: int = 1

    def entries(self, code_type: CodeType) -> tuple[VocabEntry, ...]:
        for kind, rows in self.tables:
            if kind == code_type:
                return rows
        return ()

    def entry(self, code_type: CodeType, entry_id: int) -> VocabEntry:
        return self._by_id[(code_type, entry_id)]

    def __len__(self) -> int:
        return sum(len(rows) for _, rows in self.tables)

    def forms(self, entry: VocabEntry) -> tuple[str, ...]:
        return (entry.word, *entry.variants)

    def lookup_word(self, word: str) -> tuple[VocabEntry, ...]:
        """Entries whose headword or a variant is ``word`` (by lemma keys or spelling)."""
        found = list(self._by_surface.get(surface_key(word), ()))
        node = self._trie
        for key in word_keys(fold_width(word)):
            node = node.children.get(key)
            if node is None:
                break
        else:
            found.extend(e for e in node.entries if e not in found)
        return tuple(found)

    def match_at(self, keys: list[str], surfaces: list[str], start: int) -> tuple[int, tuple[VocabEntry, ...]]:
        """Longest match starting at token ``start``: (number of tokens, entries)."""
        found = self.matches_at(keys, surfaces, start)
        return found[0] if found else (0, ())

    def matches_at(self, keys: list[str], surfaces: list[str], start: int) -> list[tuple[int, tuple[VocabEntry, ...]]]:
        """Every match starting at token ``start``, longest first: (number of tokens, entries).

        Compares UniDic lemma keys through the trie, and the folded spelling of
        the joined surfaces (so a word tokenised differently still meets).
        """
        by_length: dict[int, list[VocabEntry]] = {}
        node = self._trie
        for index in range(start, min(len(keys), start + self.max_tokens)):
            node = node.children.get(keys[index])
            if node is None:
                break
            if node.entries:
                by_length.setdefault(index - start + 1, []).extend(node.entries)
        joined = ""
        for index in range(start, min(len(surfaces), start + self.max_tokens + 2)):
            joined += surfaces[index]
            hits = self._by_surface.get(surface_key(joined))
            if hits:
                bucket = by_length.setdefault(index - start + 1, [])
                bucket.extend(e for e in hits if e not in bucket)
        return [(length, tuple(by_length[length])) for length in sorted(by_length, reverse=True)]

    def spelled(self, entry: VocabEntry, text: str) -> bool:
        """Whether ``text`` is one of the entry's forms as spelled (width and kana folded)."""
        return surface_key(text) in {surface_key(f) for f in (entry.word, *entry.variants)}


def load_vocabulary(directory: str | Path | None = None) -> Vocabulary:
    """Load and validate every ``<TYPE>.tsv`` table in ``directory`` and index it for matching."""
    directory = Path(directory) if directory is not None else default_vocab_dir()
    return _index(tuple(load_tables(directory).items()), str(directory))


def load_tables(directory: str | Path | None = None,
                code_types: tuple[CodeType, ...] | None = None) -> dict[CodeType, tuple[VocabEntry, ...]]:
    """The validated rows of the tables, by code type, without the matching index (no tokeniser needed).

    ``code_types`` reads only those tables (all eight by default); planning reads E, U and T this way.
    Rows-only loads are cached until a table file changes.
    """
    directory = Path(directory) if directory is not None else default_vocab_dir()
    if not directory.is_dir():
        raise VocabularyError("the vocabulary directory does not exist", path=str(directory), code="E201")
    wanted = tuple(code_types) if code_types is not None else tuple(CodeType)
    if code_types is None:
        for path in sorted(directory.glob("*.tsv")):
            if path.stem not in CodeType.__members__:
                raise VocabularyError(f"unknown table {path.name!r}: vocabulary tables are named "
                                      f"{', '.join(t + '.tsv' for t in CodeType.__members__)}", path=str(path),
                                      code="E205")
    missing = [t.value for t in wanted if not (directory / f"{t.value}.tsv").is_file()]
    if missing:
        raise VocabularyError(f"missing tables: {', '.join(m + '.tsv' for m in missing)}", path=str(directory),
                              code="E201")
    stamps = tuple((directory / f"{t.value}.tsv").stat().st_mtime_ns for t in wanted)
    return dict(_cached_tables(str(directory), wanted, stamps))


@functools.lru_cache(maxsize=16)
def _cached_tables(directory: str, code_types: tuple[CodeType, ...], stamps: tuple[int, ...]
                   ) -> tuple[tuple[CodeType, tuple[VocabEntry, ...]], ...]:
    return tuple((code_type, _load_table(Path(directory) / f"{code_type.value}.tsv", code_type))
                 for code_type in CodeType if code_type in code_types)


def _load_table(path: Path, code_type: CodeType) -> tuple[VocabEntry, ...]:
    try:
        lines = path.read_text(encoding="utf-8").splitlines()
    except (OSError, UnicodeDecodeError) as error:
        raise VocabularyError(f"cannot read the table: {error}", path=str(path), code="E201") from None
    header: tuple[str, ...] | None = None
    rows: list[VocabEntry] = []
    seen_ids: dict[int, int] = {}
    expected = _COLUMNS[code_type]
    for number, line in enumerate(lines, start=1):
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        cells = [c.strip() for c in line.split("\t")]
        if header is None:
            header = tuple(cells)
            if header != expected:
                raise VocabularyError(f"the header must be {' / '.join(expected)} (tab-separated), "
                                      f"not {' / '.join(header)}", path=str(path), line=number, code="E202")
            continue
        if len(cells) < 3:
            raise VocabularyError(f"{len(cells)} columns; the table has {len(expected)} "
                                  "(separate columns with tabs)", path=str(path), line=number, code="E202")
        if len(cells) > len(expected):
            raise VocabularyError(f"{len(cells)} columns; the table has {len(expected)}", path=str(path),
                                  line=number, code="E202")
        cells += [""] * (len(expected) - len(cells))
        try:
            entry_id = int(cells[0])
        except ValueError:
            raise VocabularyError(f"the id {cells[0]!r} is not an integer", path=str(path), line=number,
                                  code="E204") from None
        if entry_id in seen_ids:
            raise VocabularyError(f"duplicate id {entry_id} (first on line {seen_ids[entry_id]})", path=str(path),
                                  line=number, code="E203")
        seen_ids[entry_id] = number
        word = cells[1]
        if not word or word == "-":
            raise VocabularyError("empty word", path=str(path), line=number, code="E204")
        variants = tuple(dict.fromkeys(v.strip() for v in cells[2].split("|") if v.strip() and v.strip() not in
                                       ("-", word)))
        attributes = tuple((name, "" if value == "-" else value) for name, value in zip(expected[3:], cells[3:]))
        entry = VocabEntry(type=code_type, id=entry_id, word=word, variants=variants, attributes=attributes,
                           source=f"{path.name}:{number}")
        _validate_entry(entry, path, number)
        rows.append(entry)
    if header is None:
        raise VocabularyError("the table has no header line", path=str(path), code="E202")
    return tuple(rows)


def _validate_entry(entry: VocabEntry, path: Path, line: int) -> None:
    where = {"path": str(path), "line": line}
    if entry.type == CodeType.V:
        operation = entry.attribute("operation")
        if operation not in OPERATIONS:
            raise VocabularyError(f"V row {entry.word!r} has operation {operation!r}; it must be one of the "
                                  "canonical ids of spec section 3", code="E206", **where)
        for kind in filter(None, entry.attribute("depends").split(",")) :
            if kind.strip() not in CodeType.__members__:
                raise VocabularyError(f"V row {entry.word!r} depends on unknown code type {kind!r}", code="E206",
                                      **where)
        for kind in filter(None, entry.attribute("complements").split(",")):
            if kind.strip() not in CodeType.__members__:
                raise VocabularyError(f"V row {entry.word!r} complements unknown code type {kind!r}", code="E206",
                                      **where)
        for predicate in filter(None, entry.attribute("when").split(",")):
            name = predicate.split(":", 1)[0].strip()
            if name not in _WHEN_PREDICATES:
                raise VocabularyError(f"V row {entry.word!r} has unknown condition {predicate!r} "
                                      f"(known: {', '.join(_WHEN_PREDICATES)})", code="E206", **where)
    elif entry.type == CodeType.C:
        if entry.attribute("heat") not in HEAT_IDS:
            raise VocabularyError(f"C row {entry.word!r} has heat {entry.attribute('heat')!r}; it must be one of "
                                  f"{', '.join(HEAT_IDS)}", code="E207", **where)
    elif entry.type == CodeType.S:
        if entry.attribute("kind") not in S_KINDS:
            raise VocabularyError(f"S row {entry.word!r} has kind {entry.attribute('kind')!r}; it must be one of "
                                  f"{', '.join(S_KINDS)}", code="E206", **where)
        seconds = entry.attribute("seconds")
        if entry.attribute("kind") == "duration":
            try:
                valid = float(seconds) > 0
            except ValueError:
                valid = False
            if not valid:
                raise VocabularyError(f"S duration row {entry.word!r} needs the seconds one unit stands for "
                                      f"(a positive number), not {seconds!r}", code="E206", **where)
        elif seconds:
            raise VocabularyError(f"S row {entry.word!r} is not a duration: its seconds must be -", code="E206",
                                  **where)
    elif entry.type in (CodeType.E, CodeType.U, CodeType.T):
        for name in ("heat", "grab"):
            if entry.attribute(name) not in ("yes", "no"):
                raise VocabularyError(f"{entry.type.value} row {entry.word!r}: {name} must be yes or no",
                                      code="E208", **where)
        position = entry.attribute("base_position")
        if position:
            try:
                values = [float(v) for v in position.split(",")]
            except ValueError:
                values = []
            if len(values) != 4:
                raise VocabularyError(f"{entry.type.value} row {entry.word!r}: base_position must be x,y,z (m),"
                                      f"yaw (deg), not {position!r}", code="E208", **where)
        model = entry.attribute("model")
        if model and not model.startswith("package://"):
            raise VocabularyError(f"{entry.type.value} row {entry.word!r}: model must be a package:// URL",
                                  code="E208", **where)


_CONTEXT = "肉を"  # a verb-priming context: いれる alone is 居る, 肉をいれる is 入れる


def _is_hiragana_only(text: str) -> bool:
    return all("\u3040" <= ch <= "\u309f" or ch in "ー" for ch in text)


def _entry_key_sequences(entry: VocabEntry) -> list[tuple[str, ...]]:
    """Lemma-key sequences to index an entry under, from each form alone and in a verb context.

    A form written in hiragana only is ambiguous when tokenised out of context
    (あらう comes back as 有る, わる as 悪): its sequences are kept only when
    they share a kanji with the entry's written forms, or equal one of theirs.
    """
    written: list[tuple[str, ...]] = []
    kanji_chars: set[str] = set()
    kana_forms = []
    forms = {fold_width(f) for f in (entry.word, *entry.variants)}
    for form in (entry.word, *entry.variants):
        folded = fold_width(form)
        if _is_hiragana_only(folded):
            kana_forms.append(folded)
            continue
        form_kanji = kanji_in(folded)
        kanji_chars |= form_kanji
        for keys in (word_keys(folded), _context_keys(folded)):
            # 揚げる alone comes back as 上げる: a reading that loses every kanji of the form is another word.
            if keys and keys not in written and (not form_kanji or form_kanji & kanji_in("".join(keys)) or
                                                 "".join(keys) in forms):
                written.append(keys)
    accepted = list(written)
    for folded in kana_forms:
        for keys in (word_keys(folded), _context_keys(folded)):
            if not keys or keys in accepted:
                continue
            key_kanji = kanji_in("".join(keys))
            if keys in written or (key_kanji and key_kanji & kanji_chars) or "".join(keys) == folded or \
                    (not kanji_chars and not written and keys == _context_keys(folded)):
                accepted.append(keys)
    return accepted


def _context_keys(form: str) -> tuple[str, ...]:
    keys = word_keys(_CONTEXT + form)
    prefix = word_keys(_CONTEXT)
    if keys[:len(prefix)] != prefix:
        return ()
    return keys[len(prefix):]


# Types whose words may legitimately repeat: a V form can also be a C form (熱した) and
# numeric S units are not words of their own.
_MAY_SHARE = {frozenset({CodeType.V, CodeType.C}), frozenset({CodeType.V, CodeType.S})}


def _index(tables: tuple[tuple[CodeType, tuple[VocabEntry, ...]], ...], directory: str) -> Vocabulary:
    trie = _TrieNode()
    by_surface: dict[str, list[VocabEntry]] = {}
    by_id: dict = {}
    owner: dict[str, VocabEntry] = {}
    max_tokens = 1
    for code_type, rows in tables:
        for entry in rows:
            by_id[(code_type, entry.id)] = entry
            if code_type == CodeType.S and entry.attribute("kind") in ("duration", "temperature", "count"):
                continue  # units: matched with their numbers by the extractor, never alone
            for form in (entry.word, *entry.variants):
                spelling = surface_key(form)
                previous = owner.get(spelling)
                if previous is not None and previous.type != code_type and \
                        frozenset({previous.type, code_type}) not in _MAY_SHARE:
                    raise VocabularyError(
                        f"{form!r} is both {previous.type.value} ({previous.source}) and {code_type.value}; "
                        "a word has one code type", path=str(Path(directory) / f"{code_type.value}.tsv"),
                        line=int(entry.source.rsplit(":", 1)[1]), code="E209")
                owner.setdefault(spelling, entry)
                bucket = by_surface.setdefault(spelling, [])
                if entry not in bucket:
                    bucket.append(entry)
            for keys in _entry_key_sequences(entry):
                max_tokens = max(max_tokens, len(keys))
                node = trie
                for key in keys:
                    node = node.children.setdefault(key, _TrieNode())
                if entry not in node.entries:
                    node.entries.append(entry)
    return Vocabulary(tables=tables, directory=directory, _trie=trie, _by_surface=by_surface, _by_id=by_id,
                      max_tokens=max_tokens)
