"""vocab/*.tsv -> Vocabulary: the motion code database (the paper's Tables 1, 2 and 4).

One tab-separated table per code type, ``vocab/<TYPE>.tsv``; ``#`` lines are
comments; the first other line names the columns.  Every table has ``id``,
``word`` and ``variants`` (``|``-separated, ``-`` for none); the other
columns are the type's own (see each file's header).  Loading validates the
tables and raises :class:`VocabularyError` naming file and line:

    E201 missing table / directory            E202 unreadable or not UTF-8, bad header or column count
                                               (kitchen_planner/vocab_tables.py, the reader of every table)
    E203 duplicate ID in a table               E204 non-integer ID / empty word
    E205 unknown table (file name not a code type)
    E206 V row without a known operation id, or with unknown depends/when
    E207 C row without a known heat id         E208 bad E/U/T attribute
    E209 the same word in two tables of different types
    E210 a negative ID (negative IDs mark complemented V' codes in the output, never a table row)
    E211 the same word twice in one table (in V: twice with the same operation and condition)
    (tools/build_vocab.py adds E212, a source missing or unreadable, and E213, a malformed rule or record)

IDs are per table: E0 and U0 are different codes (the job file names objects so).

The matching index tokenises every form with UniDic, which takes seconds at this size, so it is
compiled once and kept in the user's cache directory (``$KITCHEN_PLANNER_CACHE``, ``off`` for none;
else ``$XDG_CACHE_HOME/kitchen_planner`` or ``~/.cache/kitchen_planner``) under the SHA-256 of the
tables' bytes, the code that builds and holds the index (this module, the tokeniser, the text
normaliser, types.py), the interpreter's version and the UniDic dictionary: a changed table compiles a new
index, an unwritable cache directory means compiling every time, and the file is written whole or not at
all and checked against its CRC-32 when read (its parts are decoded later, on use: see :class:`Vocabulary`).  The tables were validated when their index was compiled, so a cache
hit is a load of the same validated bytes.
"""

from __future__ import annotations

import bisect
import functools
import gc
import marshal
import os
import pickle
import sys
import time
import zlib
from dataclasses import dataclass, field
from pathlib import Path

from kitchen_planner import vocab_tables
from kitchen_planner.analysis.morphology import (is_hiragana_only, kanji_in, reading_spellings, without_okurigana,
                                                 word_keys)
from kitchen_planner.analysis.spanautomaton import SpanAutomaton
from kitchen_planner.analysis.textnorm import fold_width
from kitchen_planner.errors import KitchenPlannerError, VocabularyError
from kitchen_planner.paths import default_vocab_dir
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
_WHEN_PREDICATES = ("target", "source", "duration", "object", "object-type", "after", "with")

_COLUMNS: dict[CodeType, tuple[str, ...]] = {
    CodeType.E: ("id", "word", "variants", "model", "base_position", "heat", "grab"),
    CodeType.U: ("id", "word", "variants", "model", "base_position", "heat", "grab"),
    CodeType.T: ("id", "word", "variants", "model", "base_position", "heat", "grab"),
    CodeType.A: ("id", "word", "variants", "source"),
    CodeType.F: ("id", "word", "variants", "source"),
    CodeType.V: ("id", "word", "variants", "operation", "depends", "when", "complements"),
    CodeType.C: ("id", "word", "variants", "heat"),
    CodeType.S: ("id", "word", "variants", "kind", "ops", "seconds"),
}
#: Headers also accepted: A and F tables written before the build added the source column.
_LEGACY_COLUMNS: dict[CodeType, tuple[str, ...]] = {CodeType.A: ("id", "word", "variants"),
                                                     CodeType.F: ("id", "word", "variants")}


@functools.lru_cache(maxsize=262144)
def surface_key(text: str) -> str:
    """Width-folded spelling, for matching words across token boundaries.

    Katakana is not folded into hiragana: カラメル and からめる are different words.
    """
    return fold_width(text).replace(" ", "")


#: What a Vocabulary caches (rows and shards decoded, rows made into entries, answers about starts of
#: forms): never pickled.
_ENTRY_CACHES = ("_blocks", "_opened", "_made", "_by_type", "_by_id", "_starts", "_begins", "_spellings",
                 "_entries_of", "_words", "_automaton")
_STARTS_LIMIT = 200_000  # distinct tokens or texts answered; then started afresh

#: One table row as the compiled index keeps it: (code type, id, word, variants, attributes, source).
RowTuple = tuple[str, int, str, tuple[str, ...], tuple[tuple[str, str], ...], str]
#: Rows per encoded block: a match decodes the 16 rows around the one it needs, not a whole table.
ROW_BLOCK = 16
#: One shard decoded: (lemma-key runs -> rows, folded spellings -> rows, those spellings sorted).
Shard = tuple[dict, dict, tuple[str, ...]]
_NO_SHARD: Shard = ({}, {}, ())


@dataclass(frozen=True, eq=False)
class Vocabulary:
    """The immutable motion code database with a longest-match index over lemma keys.

    Loading the compiled index decodes almost nothing: the rows (every table row, table after table, as
    plain tuples) are kept in ``row_blocks`` of :data:`ROW_BLOCK` rows, and the index in ``shards``, one
    per first character, each ``marshal``-encoded and decoded the first time a lookup needs it (an
    analysis meets a few hundred of the thousand first characters).  A row becomes a :class:`VocabEntry`
    the first time it is asked for (always the same object).  The index refers to rows by their number:
    a shard maps every lemma-key sequence whose first key starts with its character, and every prefix of
    one, to the rows whose form ends there (empty for a prefix only), and each folded spelling starting
    with its character to its rows; its sorted spellings tell whether some form starts with a text, so
    that a match stops growing as soon as none does.
    """

    row_blocks: tuple[bytes, ...]
    row_count: int
    directory: str
    _tables: tuple[tuple[CodeType, int, int], ...] = field(repr=False, default=())  # type, first row, end
    shards: dict = field(repr=False, default_factory=dict)  # first character -> marshal of a Shard
    max_tokens: int = 1
    digest: str = ""  # what the compiled index depends on (tables_digest), "" when loaded without the cache

    def __post_init__(self) -> None:
        self._forget_entries()

    # The caches (entries made so far, answers given) are never pickled: started afresh when unpickled.
    def __getstate__(self) -> dict:
        return {name: value for name, value in self.__dict__.items() if name not in _ENTRY_CACHES}

    def __setstate__(self, state: dict) -> None:
        self.__dict__.update(state)
        self._forget_entries()

    def _forget_entries(self) -> None:
        object.__setattr__(self, "_blocks", [None] * len(self.row_blocks))
        object.__setattr__(self, "_opened", {})
        object.__setattr__(self, "_made", [None] * self.row_count)
        object.__setattr__(self, "_by_type", {})
        object.__setattr__(self, "_by_id", {})
        object.__setattr__(self, "_starts", {})
        object.__setattr__(self, "_begins", {})
        object.__setattr__(self, "_spellings", {})
        object.__setattr__(self, "_entries_of", {})  # rows of one match -> their entries
        object.__setattr__(self, "_words", {})  # word -> lookup_word's answer
        object.__setattr__(self, "_automaton", None)  # matches_at's automaton (spanautomaton.py), made when first asked

    def _row(self, row: int) -> RowTuple:
        """Row number ``row`` as a plain tuple (its block decoded once)."""
        block = self._blocks[row // ROW_BLOCK]
        if block is None:
            block = self._blocks[row // ROW_BLOCK] = marshal.loads(self.row_blocks[row // ROW_BLOCK])
        return block[row % ROW_BLOCK]

    def _shard(self, first: str) -> Shard:
        """The index part of forms whose key run or spelling starts with the character ``first``."""
        shard = self._opened.get(first)
        if shard is None:
            blob = self.shards.get(first)
            shard = self._opened[first] = _NO_SHARD if blob is None else marshal.loads(blob)
        return shard

    def _entry(self, row: int) -> VocabEntry:
        """The entry of row number ``row``, made once."""
        entry = self._made[row]
        if entry is None:
            code_type, entry_id, word, variants, attributes, source = self._row(row)
            entry = self._made[row] = VocabEntry(type=CodeType(code_type), id=entry_id, word=word,
                                                 variants=variants, attributes=attributes, source=source)
        return entry

    @property
    def tables(self) -> tuple[tuple[CodeType, tuple[VocabEntry, ...]], ...]:
        return tuple((code_type, self.entries(code_type)) for code_type, _, _ in self._tables)

    def entries(self, code_type: CodeType) -> tuple[VocabEntry, ...]:
        found = self._by_type.get(code_type)
        if found is None:
            found = ()
            for kind, first, end in self._tables:
                if kind == code_type:
                    found = tuple(self._entry(row) for row in range(first, end))
            self._by_type[code_type] = found
        return found

    def entry(self, code_type: CodeType, entry_id: int) -> VocabEntry:
        numbers = self._by_id.get(code_type)
        if numbers is None:  # id -> row number, for this table
            numbers = self._by_id[code_type] = {self._row(row)[1]: row for kind, first, end in self._tables
                                                if kind == code_type for row in range(first, end)}
        if entry_id not in numbers:
            raise KeyError((code_type, entry_id))
        return self._entry(numbers[entry_id])

    def __len__(self) -> int:
        return self.row_count

    def forms(self, entry: VocabEntry) -> tuple[str, ...]:
        return (entry.word, *entry.variants)

    def lookup_word(self, word: str) -> tuple[VocabEntry, ...]:
        """Entries whose headword or a variant is ``word`` (by lemma keys or spelling), answered once per word
        (ingredient names, compound verbs' parts and inferred nouns are asked again and again)."""
        found = self._words.get(word)
        if found is None:
            found = _kept(self._words, word, self._lookup_word(word))
        return found

    def _lookup_word(self, word: str) -> tuple[VocabEntry, ...]:
        spelled = surface_key(word)
        opened = self._opened
        found = list((opened.get(spelled[:1]) or self._shard(spelled[:1]))[1].get(spelled, ()))
        keys = word_keys(fold_width(word))
        if keys:
            by_keys = (opened.get(keys[0][:1]) or self._shard(keys[0][:1]))[0]
            found.extend(row for row in by_keys.get(keys, ()) if row not in found)
        made = self._made
        return tuple(made[row] or self._entry(row) for row in found)

    def match_at(self, keys: list[str], surfaces: list[str], start: int) -> tuple[int, tuple[VocabEntry, ...]]:
        """Longest match starting at token ``start``: (number of tokens, entries)."""
        found = self.matches_at(keys, surfaces, start)
        return found[0] if found else (0, ())

    def matches_at(self, keys: list[str], surfaces: list[str], start: int) -> list[tuple[int, tuple[VocabEntry, ...]]]:
        """Every match starting at token ``start``, longest first: (number of tokens, entries).

        :meth:`search_at`'s answer, from the automaton that makes each of its walks once per sequence of
        tokens (spanautomaton.py).
        """
        automaton = self.__dict__.get("_automaton")
        if automaton is None:
            automaton = SpanAutomaton(self)
            object.__setattr__(self, "_automaton", automaton)
        return automaton.matches_at(keys, surfaces, start)

    def search_at(self, keys: list[str], surfaces: list[str], start: int) -> list[tuple[int, tuple[VocabEntry, ...]]]:
        """Every match starting at token ``start``, longest first: (number of tokens, entries), by walking.

        Compares UniDic lemma keys through the key index, and the folded spelling
        of the joined surfaces (so a word tokenised differently still meets).
        """
        if start >= len(keys):
            return []
        may_start = self._starts.get((keys[start], surfaces[start]))
        if not (may_start or may_start is None and self.may_start_at(keys[start], surfaces[start])):
            return []  # what both searches below look at first: no form starts with this token (most tokens)
        by_length: dict[int, list[int]] = {}  # rows, by the number of tokens they span
        if start < len(keys):
            first = keys[start][:1]  # every run from here starts with this key
            by_keys = (self._opened.get(first) or self._shard(first))[0]
            key_run: tuple[str, ...] = ()
            for index in range(start, min(len(keys), start + self.max_tokens)):
                key_run += (keys[index],)
                ending = by_keys.get(key_run)
                if ending is None:
                    break  # no form's key sequence starts with this run
                if ending:
                    by_length[index - start + 1] = list(ending)
        spellings = self._spellings
        joined = ""
        for index in range(start, min(len(surfaces), start + self.max_tokens + 2)):
            joined += surfaces[index]
            hits, going_on = spellings.get(joined) or self._spelling_state(joined)
            if hits is None:
                if going_on:
                    continue
                break  # no form is spelled starting with this text
            bucket = by_length.setdefault(index - start + 1, [])
            bucket.extend(row for row in hits if row not in bucket)
        if not by_length:
            return []
        entries_of = self._entries_of
        found = []
        for length in sorted(by_length, reverse=True):
            rows = tuple(by_length[length])
            entries = entries_of.get(rows)
            if entries is None:  # the entries of a set of rows, made once (a vocabulary has few such sets)
                entries = entries_of[rows] = tuple(self._made[row] or self._entry(row) for row in rows)
            found.append((length, entries))
        return found

    def _spelling_state(self, joined: str) -> tuple[tuple[int, ...] | None, bool]:
        """(rows of the forms spelled ``joined`` once folded, or None; whether some longer form's spelling starts
        with it), answered once per text: what ``matches_at`` asks of each run of surfaces."""
        spelled = surface_key(joined)
        hits = self._shard(spelled[:1])[1].get(spelled)  # NFKC may fold a mark into the first letter: its shard
        return _kept(self._spellings, joined, (hits, hits is None and self._begins_a_spelling(spelled)))

    def _begins_a_spelling(self, text: str) -> bool:
        """Whether ``text`` is the start of a longer folded spelling of some form (answered once per text)."""
        found = self._begins.get(text)
        if found is None:
            spellings = self._shard(text[:1])[2]  # the spellings that start with text are in its shard
            after = bisect.bisect_right(spellings, text)  # and follow it in order
            found = _kept(self._begins, text,
                          bool(text) and after < len(spellings) and spellings[after].startswith(text))
        return found

    def may_start_at(self, key: str, surface: str) -> bool:
        """Whether some form could start at a token with this key and surface: what ``matches_at`` looks
        at first (a token for which this is false starts no match at all).  Answered once per token."""
        found = self._starts.get((key, surface))
        if found is None:
            spelled = surface_key(surface)
            found = _kept(self._starts, (key, surface),
                          (key,) in self._shard(key[:1])[0] or spelled in self._shard(spelled[:1])[1] or
                          self._begins_a_spelling(spelled))
        return found

    def spelled(self, entry: VocabEntry, text: str) -> bool:
        """Whether ``text`` is one of the entry's forms as spelled (width and kana folded)."""
        return surface_key(text) in {surface_key(f) for f in (entry.word, *entry.variants)}


def _kept(cache: dict, key, value):
    """Store ``value`` under ``key`` in one of the per-text answer caches, emptied when it holds _STARTS_LIMIT
    answers (memory stays flat over any number of recipes); returns ``value``."""
    if len(cache) >= _STARTS_LIMIT:
        cache.clear()
    cache[key] = value
    return value


def parse_row_id(text: str, path: Path, line: int) -> int:
    """A table row's ID: an integer of 0 or more (E204, E210)."""
    try:
        entry_id = int(text)
    except ValueError:
        raise VocabularyError(f"the id {text!r} is not an integer", path=str(path), line=line, code="E204") from None
    if entry_id < 0:
        raise VocabularyError(f"the id {entry_id} is negative: negative IDs mark complemented operations (V') in "
                              "the output; a table row needs an ID of 0 or more", path=str(path), line=line,
                              code="E210")
    return entry_id


def load_vocabulary(directory: str | Path | None = None, *, use_cache: bool = True) -> Vocabulary:
    """Load and validate every ``<TYPE>.tsv`` table in ``directory`` and index it for matching.

    The compiled index comes from the on-disk cache when the tables' bytes are unchanged (module
    docstring); ``use_cache=False`` compiles it afresh and writes nothing.
    """
    directory = Path(directory) if directory is not None else default_vocab_dir()
    digest = _stamped_tables_digest(directory) if use_cache else None
    cache_file = _cache_file(digest) if digest else None
    if cache_file is not None:
        cached = _read_cached_index(cache_file, str(directory))
        if cached is not None:
            object.__setattr__(cached, "digest", digest)
            return cached
    tables = tuple(load_tables(directory).items())
    check_across_tables(tables, directory)
    vocabulary = _index(tables, str(directory))
    if cache_file is not None:
        _write_cached_index(cache_file, vocabulary)
        object.__setattr__(vocabulary, "digest", digest)
    return vocabulary


def validate_directory(directory: str | Path) -> dict[CodeType, tuple[VocabEntry, ...]]:
    """Every load-time check (E201-E211) of a vocabulary directory, without compiling the index."""
    tables = load_tables(directory)
    check_across_tables(tuple(tables.items()), Path(directory))
    return tables


# ---------------------------------------------------------------------------
# The compiled-index cache

#: Bump when the pickled layout of :class:`Vocabulary` changes.
_INDEX_FORMAT = 5
#: What else the compiled index's bytes depend on: its blocks and shards are ``marshal`` data, whose format
#: may change between Python versions.
_INDEX_ENCODING = (f"index-format {_INDEX_FORMAT}; marshal {marshal.version}; "
                   f"python {sys.version_info[0]}.{sys.version_info[1]}")


def cache_directory() -> Path | None:
    """Where compiled indexes are kept: ``$KITCHEN_PLANNER_CACHE`` (``off``: nowhere), else the user cache dir."""
    override = os.environ.get("KITCHEN_PLANNER_CACHE")
    if override is not None:
        return None if override.strip().lower() in ("", "off", "0", "none") else Path(override)
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base) / "kitchen_planner"


def tables_digest(directory: str | Path) -> str | None:
    """SHA-256 of what the compiled index depends on: the table files, this code, the tokeniser and UniDic."""
    import hashlib

    directory = Path(directory)
    digest = hashlib.sha256(f"{_INDEX_ENCODING}\n".encode())
    try:
        for path in sorted(directory.glob("*.tsv")):
            digest.update(path.name.encode() + b"\0" + path.read_bytes() + b"\0")
        for module in (__file__, _morphology_file(), _textnorm_file(), _types_file(), vocab_tables.__file__):
            digest.update(Path(module).read_bytes())
        digest.update(_dictionary_identity().encode())
    except OSError:
        return None  # unreadable: the uncached load reports it with its code
    return digest.hexdigest()


def _stamped_tables_digest(directory: Path) -> str | None:
    """:func:`tables_digest`, taken from the stamp of an earlier process when no file it reads has changed."""
    files = [*sorted(directory.glob("*.tsv")), Path(__file__), Path(_morphology_file()), Path(_textnorm_file()),
             Path(_types_file()), Path(vocab_tables.__file__)]
    return stamped_digest("vocab-index", files, f"{_INDEX_ENCODING}; {_dictionary_identity()}",
                          lambda: tables_digest(directory))


#: A file changed less than this long before its stamp is taken is hashed again next time (seconds): the
#: file system's clock is coarse, so an edit in the same tick could leave size and mtime unchanged.
_RACY_STAMP_S = 2.0


def stamped_digest(kind: str, files, context: str, compute):
    """``compute()`` (a content digest of ``files`` and ``context``), or the digest an earlier process
    recorded for them when every file has the same path, size, mtime and inode as then (and ``context``,
    e.g. the digest of what they build on, is the same).

    Reading and hashing the files costs more than the rest of a cached start-up; a stat does not.  The
    stamp is a text file in the cache directory, written whole or not at all, and never for a file
    modified within :data:`_RACY_STAMP_S` of now (the racily-clean case: it is hashed again next time).
    """
    directory = cache_directory()
    if directory is None:
        return compute()
    try:
        stats = [(str(path), os.stat(path)) for path in files]
    except OSError:
        return compute()  # unreadable: compute() reports it its own way
    names = "\0".join(name for name, _ in stats)
    stamp_file = directory / f"{kind}-stamp-{zlib.crc32(names.encode()):08x}.txt"
    key = "\n".join([context, *(f"{name}\t{st.st_size}\t{st.st_mtime_ns}\t{st.st_ino}" for name, st in stats)])
    try:
        recorded_key, _, digest = stamp_file.read_text(encoding="utf-8").rpartition("\n\n")
        if recorded_key == key and len(digest) == 64:
            return digest
    except (OSError, UnicodeDecodeError):
        pass
    digest = compute()
    newest_ns = max((st.st_mtime_ns for _, st in stats), default=0)
    if digest is not None and newest_ns < (time.time() - _RACY_STAMP_S) * 1e9:
        _write_stamp(stamp_file, key + "\n\n" + digest, f"{kind}-stamp-*.txt")
    return digest


def _write_stamp(path: Path, text: str, pattern: str) -> None:
    from kitchen_planner.files import OutputSet

    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        with OutputSet([path]) as outputs:
            outputs.write_bytes(path, text.encode("utf-8"))
    except (OSError, KitchenPlannerError):
        return
    _prune_cache(path, pattern)


def _morphology_file() -> str:
    from kitchen_planner.analysis import morphology
    return morphology.__file__


def _types_file() -> str:
    from kitchen_planner import types
    return types.__file__


def _textnorm_file() -> str:
    from kitchen_planner.analysis import textnorm
    return textnorm.__file__


@functools.lru_cache(maxsize=1)
def _dictionary_identity() -> str:
    """The tokeniser's identity: fugashi's and the UniDic dictionary's files (size, mtime), read without
    starting a tagger or scanning package metadata (both cost more than the whole cached load)."""
    parts = []
    for module_name, relative in (("fugashi", None), ("unidic_lite", "dicdir/sys.dic"), ("unidic", "dicdir/sys.dic")):
        try:
            module = __import__(module_name)
            path = Path(module.__file__)
            path = path.parent / relative if relative else path
            stat = path.stat()
            parts.append(f"{module_name} {path} {stat.st_size} {stat.st_mtime_ns}")
        except (ImportError, OSError, AttributeError, TypeError):
            continue
    return "; ".join(parts)


def _cache_file(digest: str) -> Path | None:
    directory = cache_directory()
    return None if directory is None else directory / f"vocab-index-{digest[:32]}.pickle"


_MISSING = object()


def _read_pickle(path: Path):
    """The value pickled at ``path``, or ``_MISSING`` when the file is absent, damaged or foreign."""
    try:
        with open(path, "rb") as stream:
            data = stream.read()
    except OSError:
        return _MISSING
    return _unpickled(data)


def _unpickled(data):
    """The value pickled in ``data`` (bytes), or ``_MISSING`` when it is damaged or foreign."""
    collecting = gc.isenabled()
    gc.disable()  # unpickling thousands of small objects: the collector would double the time
    try:
        return pickle.loads(data)
    except (EOFError, pickle.UnpicklingError, AttributeError, ImportError, IndexError, KeyError,
            TypeError, ValueError, RecursionError, MemoryError):  # compile afresh, overwrite it
        return _MISSING
    finally:
        if collecting:
            gc.enable()


def _write_pickle(path: Path, value, pattern: str, *, checksum: bool = False) -> None:
    """Write ``value`` whole (temporary file, rename) or not at all: a cache is never required.
    With ``checksum`` the pickle is followed by its CRC-32 (4 bytes, little-endian)."""
    from kitchen_planner.files import OutputSet

    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        data = pickle.dumps(value, protocol=pickle.HIGHEST_PROTOCOL)
        if checksum:
            data += zlib.crc32(data).to_bytes(4, "little")
        with OutputSet([path]) as outputs:
            outputs.write_bytes(path, data)
    except (OSError, KitchenPlannerError, pickle.PicklingError, RecursionError):
        return
    _prune_cache(path, pattern)


def _read_cached_index(path: Path, directory: str) -> Vocabulary | None:
    """The index written by :func:`_write_cached_index`, or None when absent, damaged or foreign: its
    blocks and shards are decoded later, on use, so the whole file is checked against its CRC-32 first."""
    try:
        with open(path, "rb") as stream:
            data = stream.read()
    except OSError:
        return None
    body = memoryview(data)[:-4]
    if len(data) < 4 or zlib.crc32(body) != int.from_bytes(data[-4:], "little"):
        return None
    vocabulary = _unpickled(body)
    if not isinstance(vocabulary, Vocabulary):
        return None
    object.__setattr__(vocabulary, "directory", directory)
    return vocabulary


def _write_cached_index(path: Path, vocabulary: Vocabulary) -> None:
    _write_pickle(path, vocabulary, "vocab-index-*.pickle", checksum=True)


def cached_derivation(kind: str, digest: str | None, build):
    """``build()``, or the value a process computed before under the same ``digest`` (a SHA-256 of
    everything the value depends on), from the same cache directory as the compiled index.

    For per-process set-up derived from files (the phrase tables, the extractor's verb-stem index): a
    damaged, foreign or missing file means building afresh; a failed write is ignored.
    """
    directory = cache_directory()
    if not digest or directory is None:
        return build()
    path = directory / f"{kind}-{digest[:32]}.pickle"
    value = _read_pickle(path)
    if value is _MISSING:
        value = build()
        _write_pickle(path, value, f"{kind}-*.pickle")
    return value


def content_digest(*parts: bytes | str) -> str:
    """SHA-256 over ``parts`` (each separated, so that ("ab", "c") differs from ("a", "bc"))."""
    import hashlib

    digest = hashlib.sha256()
    for part in parts:
        data = part.encode() if isinstance(part, str) else part
        digest.update(len(data).to_bytes(8, "little") + data)
    return digest.hexdigest()


#: Compiled indexes kept at once (one per vocabulary directory state; each about 1 MB).
_CACHE_KEEP = 8


def _prune_cache(current: Path, pattern: str = "vocab-index-*.pickle") -> None:
    """Delete all but the most recently used files matching ``pattern`` (never ``current``)."""
    try:
        others = sorted((p for p in current.parent.glob(pattern) if p != current),
                        key=lambda p: p.stat().st_mtime, reverse=True)
        for stale in others[_CACHE_KEEP - 1:]:
            stale.unlink()
    except OSError:
        pass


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
    stamps = tuple(_stamp(directory / f"{t.value}.tsv") for t in wanted)
    return dict(_cached_tables(str(directory), wanted, stamps))


def _stamp(path: Path) -> tuple[int, int, int]:
    """What tells a changed file without reading it: mtime, size and inode (mtimes alone can tie)."""
    stat = path.stat()
    return stat.st_mtime_ns, stat.st_size, stat.st_ino


@functools.lru_cache(maxsize=16)
def _cached_tables(directory: str, code_types: tuple[CodeType, ...], stamps: tuple
                   ) -> tuple[tuple[CodeType, tuple[VocabEntry, ...]], ...]:
    return tuple((code_type, _load_table(Path(directory) / f"{code_type.value}.tsv", code_type))
                 for code_type in CodeType if code_type in code_types)


def _load_table(path: Path, code_type: CodeType) -> tuple[VocabEntry, ...]:
    rows: list[VocabEntry] = []
    seen_ids: dict[int, int] = {}
    seen_forms: dict[str, list[tuple[int, VocabEntry]]] = {}
    legacy = (_LEGACY_COLUMNS[code_type],) if code_type in _LEGACY_COLUMNS else ()
    table = vocab_tables.read_table(path, _COLUMNS[code_type], also=legacy, least=3)  # E202: unreadable, header, cells
    expected = table.header
    for row in table.rows:
        number, cells = row.line, row.cells
        entry_id = parse_row_id(cells[0], path, number)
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
        _check_repeated_forms(entry, seen_forms, path, number)
        rows.append(entry)
    return tuple(rows)


def _check_repeated_forms(entry: VocabEntry, seen: dict[str, list[tuple[int, VocabEntry]]], path: Path,
                          line: int) -> None:
    """E211: a word written in two rows of one table.  V rows may share a word as different senses
    (取る: transfer, trim; 置く with a duration: rest), told apart by operation or condition."""
    sense = (entry.attribute("operation"), entry.attribute("when"))
    for form in dict.fromkeys(surface_key(f) for f in (entry.word, *entry.variants)):
        for first_line, first in seen.get(form, ()):
            if entry.type == CodeType.V and (first.attribute("operation"), first.attribute("when")) != sense:
                continue
            raise VocabularyError(f"{form!r} is already a word of line {first_line} ({first.word}); a word has one "
                                  "row" + (" per operation and condition" if entry.type == CodeType.V else ""),
                                  path=str(path), line=line, code="E211")
        seen.setdefault(form, []).append((line, entry))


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
        if is_hiragana_only(folded):
            kana_forms.append(folded)
            continue
        form_kanji = kanji_in(folded)
        kanji_chars |= form_kanji
        for keys in (word_keys(folded), _context_keys(folded), _polite_keys(folded)):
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


def _polite_keys(form: str) -> tuple[str, ...]:
    """The lemma keys of a verb form ending in る read through its polite stem (休める alone and after 肉を comes back
    as 休む's potential; 休めます is 休める), so the form is matched however it is inflected (spec section 1: a word
    is matched on its dictionary form, 入れ/入れて/入れます are one word).  () for other forms."""
    if not form.endswith("る") or len(form) < 2:
        return ()
    keys = word_keys(_CONTEXT + form[:-1] + "ます")
    prefix = word_keys(_CONTEXT)
    if keys[:len(prefix)] != prefix or len(keys) < len(prefix) + 2 or keys[-1] != "ます" or \
            not keys[-2].endswith("る"):
        return ()  # 切ます, 盛ます: a godan verb's stem is not this one's
    keys = keys[len(prefix):-1]
    # every kanji of the reading is written in the form: きる read as 来る is another word
    return keys if kanji_in("".join(keys)) <= kanji_in(form) else ()


def _context_keys(form: str) -> tuple[str, ...]:
    keys = word_keys(_CONTEXT + form)
    prefix = word_keys(_CONTEXT)
    if keys[:len(prefix)] != prefix:
        return ()
    return keys[len(prefix):]


# Types whose words may legitimately repeat: a V form can also be a C form (熱した) and
# numeric S units are not words of their own.
_MAY_SHARE = {frozenset({CodeType.V, CodeType.C}), frozenset({CodeType.V, CodeType.S})}


def check_across_tables(tables: tuple[tuple[CodeType, tuple[VocabEntry, ...]], ...], directory: str | Path) -> None:
    """E209: a word in two tables of different code types (V with C, and V with S units, may share)."""
    owner: dict[str, VocabEntry] = {}
    for code_type, rows in tables:
        for entry in rows:
            if code_type == CodeType.S and entry.attribute("kind") in ("duration", "temperature", "count"):
                continue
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


def _index(tables: tuple[tuple[CodeType, tuple[VocabEntry, ...]], ...], directory: str) -> Vocabulary:
    rows: list[RowTuple] = []
    spans: list[tuple[CodeType, int, int]] = []
    by_keys: dict[tuple[str, ...], list[int]] = {}
    by_surface: dict[str, list[int]] = {}
    max_tokens = 1
    for code_type, entries in tables:
        first = len(rows)
        for entry in entries:
            row = len(rows)
            rows.append((entry.type.value, entry.id, entry.word, entry.variants, entry.attributes, entry.source))
            if code_type == CodeType.S and entry.attribute("kind") in ("duration", "temperature", "count"):
                continue  # units: matched with their numbers by the extractor, never alone
            forms = (entry.word, *entry.variants)
            unwritten = tuple(folded for form in forms if (folded := without_okurigana(form))) \
                if code_type.value in "EUTAF" else ()  # 卵焼鍋 for 卵焼き鍋 (spec section 1: one word)
            for form in (*forms, *reading_spellings(entry), *unwritten):
                bucket = by_surface.setdefault(surface_key(form), [])
                if row not in bucket:
                    bucket.append(row)
            for keys in _entry_key_sequences(entry):
                max_tokens = max(max_tokens, len(keys))
                for size in range(1, len(keys)):
                    by_keys.setdefault(keys[:size], [])
                ending = by_keys.setdefault(keys, [])
                if row not in ending:
                    ending.append(row)
        spans.append((code_type, first, len(rows)))
    vocabulary = Vocabulary(row_blocks=_encoded_blocks(rows), row_count=len(rows), directory=directory,
                            _tables=tuple(spans), shards=_encoded_shards(by_keys, by_surface),
                            max_tokens=max_tokens)
    vocabulary._made[:] = [entry for _, entries in tables for entry in entries]  # the rows just read
    return vocabulary


def _encoded_blocks(rows: list[RowTuple]) -> tuple[bytes, ...]:
    """The rows, :data:`ROW_BLOCK` to a ``marshal`` block."""
    return tuple(marshal.dumps(tuple(rows[first:first + ROW_BLOCK])) for first in range(0, len(rows), ROW_BLOCK))


def _encoded_shards(by_keys: dict[tuple[str, ...], list[int]], by_surface: dict[str, list[int]]) -> dict[str, bytes]:
    """The index split by first character (of the first key, of the spelling), each part ``marshal``-encoded."""
    parts: dict[str, tuple[dict, dict]] = {}
    for run, rows in by_keys.items():
        parts.setdefault(run[0][:1], ({}, {}))[0][run] = tuple(rows)
    for spelling, rows in by_surface.items():
        parts.setdefault(spelling[:1], ({}, {}))[1][spelling] = tuple(rows)
    return {first: marshal.dumps((keys, spellings, tuple(sorted(spellings))))
            for first, (keys, spellings) in parts.items()}
