"""The phrase tables (vocab/phrases/*.tsv): the analysis's rules written as data.

Each table lists phrases that one rule of extraction, sequencing or exclusion
looks for (comment endings, conditional markers, what drain removes, ...).
A row is ``pattern, meaning, rule, example, source``: the phrase, what it
means to the rule (a value from the table's own list), the spec section, a
sentence it occurs in and where that sentence came from.  Patterns and
examples are width-folded on loading, as sentences are before analysis, and
every example must contain its pattern: a row that cannot be checked is
refused with a coded error naming file and line (E220-E224; E202 a malformed table:
kitchen_planner/vocab_tables.py).

The tables are read once per process from ``$KITCHEN_PLANNER_VOCAB/phrases``
when that folder exists, else from the bundled ``vocab/phrases``.
"""

from __future__ import annotations

import functools
import re
import unicodedata
from dataclasses import dataclass
from pathlib import Path

from kitchen_planner import vocab_tables
from kitchen_planner.analysis.textnorm import fold_width
from kitchen_planner.errors import VocabularyError
from kitchen_planner.paths import REPOSITORY_ROOT, default_vocab_dir

COLUMNS = ("pattern", "meaning", "rule", "example", "source")

# table name -> the meanings its rows may have
TABLE_MEANINGS: dict[str, tuple[str, ...]] = {
    "removed": ("drain", "wipe", "skim", "trim"),
    "clause_endings": ("time", "purpose", "comment", "modifier", "nominal", "proportion", "formal", "degree", "kept", "reason"),
    "auxiliary_verbs": ("auxiliary",),
    "evaluations": ("evaluation",),
    "conditionals": ("sentence", "clause", "framing", "none"),
    "comments": ("ending", "anywhere", "decisive", "sufficient"),
    "not_procedure": ("start", "end", "dish"),
    "references": ("reference",),
    "food_hints": ("A", "F"),
    "food_parts": ("part", "not_part", "region"),
    "group_tails": ("group",),
    "word_durations": ("duration",),
    "word_counts": ("count",),
    "alternative_marks": ("alternative",),
    "tenths_words": ("degree", "fill", "minutes"),
    "counted_verbs": ("verb",),
    "quantity_prefixes": ("quantity",),
    "places_on_food": ("place",),
    "sequence_verbs": ("sequence",),
    "headings": ("heading",),
    "not_s_adverbs": ("sequence", "quantity", "attitude"),
    "intransitive_verbs": tuple(sorted({"dissolve", "simmer", "rest", "boil", "heat", "bake", "parboil", "steam",
                                        "deep_fry", "stir_fry", "mix"})),
    "sentence_breaks": ("break",),
    "tips": ("label",),
    "sheets": ("sheet", "cloth", "fabric", "mould"),
    "continuations": ("continued",),
    "grips": ("grip",),
    "orientations": ("facing",),
    "result_verbs": ("marinate", "rest", "parboil", "simmer", "bake", "steam", "boil"),
    "portion_verbs": ("shape",),
    "chain_restatements": ("heat",),
    "respellings": (),  # the meaning is the spelling to write instead (see RESPELLING_TABLES)
    "making_words": ("making", "own"),
    "own_compounds": ("word",),
    "control_names": ("control",),
    "aspect_tails": ("aspect",),
    "not_objects": ("along", "except", "purpose", "measure", "absent", "unused"),
    "group_mark_neighbours": ("neighbour",),
    "object_senses": (),  # the meaning is the V headword whose operation the object cancels (see FREE_TABLES)
    "intransitive_forms": ("intransitive",),
    "remark_shapes": ("final", "reason", "advice", "tasting", "warning", "concession", "cleanup", "reader", "judgement",
                      "obligation", "adjust", "eating", "serving", "editorial", "byline", "information",
                      "address", "tip", "nominal", "proverb", "state", "more", "use", "make", "question",
                      "hearsay", "depends", "alternative", "potential", "leftover",
                      "steplabel",
                      "consequence", "event", "aftermeal", "also", "writer", "shortage",
                      "topup", "excess", "approval", "account", "household", "helpful", "hypothetical", "selection",
                      "repeat", "permission", "safety", "prohibition", "done", "appliance", "omission", "appliance_control"),
    "condition_words": ("word", "ending"),
    "pointers": ("pointer",),
    "exclusion_predicates": ("copula", "stative", "result", "forbidding", "progressive", "person", "work", "saying",
                             "degree"),
}

# Tables whose meaning is free text: the spelling that replaces the pattern, of the same length (offsets
# stay valid), and different from it.
RESPELLING_TABLES = ("respellings",)

# Tables whose meaning is free text naming a V row's headword (a dictionary form, checked non-empty here; the
# sequencer compares it with the headword of the row a verb resolved to).
FREE_TABLES = ("object_senses",)

# Tables whose rows are UniDic lemma keys: the example must contain a token with that key.
LEMMA_TABLES = ("intransitive_verbs", "own_compounds", "aspect_tails")

# Polite and sentence-final particles that may follow a sentence-final phrase (美味しいですよ).
FINAL_PARTICLES = "です|ですよ|ですね|よ|ね|な|わ|ー"

# Closing marks that may follow a sentence-final phrase (美味しい♪, 完成！).
CLOSING_MARKS = "。！？!?．.…ー〜♪☆★ \t\u3000"


@dataclass(frozen=True)
class PhraseRow:
    pattern: str
    meaning: str
    rule: str
    example: str
    source: str
    line: int  # line number in its file


@dataclass(frozen=True)
class PhraseTable:
    name: str
    path: str
    rows: tuple[PhraseRow, ...]

    def patterns(self, *meanings: str) -> tuple[str, ...]:
        """The patterns with one of ``meanings`` (all patterns when none is given), longest first."""
        chosen = [r.pattern for r in self.rows if not meanings or r.meaning in meanings]
        return tuple(sorted(dict.fromkeys(chosen), key=len, reverse=True))

    def meaning(self, pattern: str) -> str | None:
        return next((r.meaning for r in self.rows if r.pattern == pattern), None)

    def longest_prefix(self, text: str) -> PhraseRow | None:
        """The row with the longest pattern that ``text`` starts with."""
        best = None
        for row in self._by_first_char().get(text[:1], ()):
            if text.startswith(row.pattern) and (best is None or len(row.pattern) > len(best.pattern)):
                best = row
        return best

    def may_start(self, first: str) -> bool:
        """Whether some pattern starts with the character ``first`` (a cheap test before building a text)."""
        return first in self._by_first_char()

    def _by_first_char(self) -> dict[str, tuple[PhraseRow, ...]]:
        index = self.__dict__.get("_index")
        if index is None:
            grouped: dict[str, list[PhraseRow]] = {}
            for row in self.rows:
                grouped.setdefault(row.pattern[:1], []).append(row)
            index = {k: tuple(v) for k, v in grouped.items()}
            object.__setattr__(self, "_index", index)  # a cache of the frozen rows, computed once
        return index

    def alternation(self, *meanings: str) -> str:
        """A regular-expression alternation of the patterns (escaped), for building matchers."""
        return "|".join(re.escape(p) for p in self.patterns(*meanings))

    def ending_pattern(self, *meanings: str) -> PhraseEnding:
        """Whether a text ends with one of the patterns, then only polite or final particles and closing
        marks (美味しいですよ♪, 完成！): see :class:`PhraseEnding`."""
        return PhraseEnding(self.patterns(*meanings))


class PhraseEnding:
    """A sentence-final phrase test: ``search(text)`` is true when ``text`` ends with one of ``phrases``
    followed by nothing but :data:`FINAL_PARTICLES` and then :data:`CLOSING_MARKS` (美味しいですよ♪), emoji too, before
    any hashtags that close the line (卵を入れる #簡単 ends on 入れる).

    The text the regular expression ``(?:P1|P2|…)(?:です|…)*[。！…]*$`` finds (the same test, a line
    break at the very end included), by string comparison: a table of a few hundred phrases would cost
    each process milliseconds to compile as a regular expression; this costs nothing to build (nor does
    its class: a matcher, not a value passed between stages, it is a plain class).
    """

    __slots__ = ("phrases",)

    def __init__(self, phrases: tuple[str, ...]) -> None:
        self.phrases = tuple(phrases)

    def __repr__(self) -> str:
        return f"PhraseEnding({len(self.phrases)} phrases)"

    def search(self, text: str) -> bool:
        ends = [len(text)]
        if text.endswith("\n"):  # `$` also matches before a final line break
            ends.append(len(text) - 1)
        tags = _HASHTAG_TAIL.search(text) if "#" in text or "＃" in text else None  # (the tail has a mark)
        if tags is not None and tags.start() > 0:  # 卵を入れる #簡単: the tags are no part of the ending
            ends = [tags.start()]
        phrases = self.phrases or ("",)  # no phrase: the empty alternation, which always matches
        for end in ends:
            for position in _particle_tail_starts(text, end):
                if text.endswith(phrases, 0, position):
                    return True
        return False


#: Hashtags that close a line (…入れてね〜 #きんぴら #作り置き): a # and a word that is no number (#1 is no tag).
_HASHTAG_TAIL = re.compile(r"(?:[\s\u3000]*[#＃](?![0-9０-９])[^\s\u3000#＃]+)+[\s\u3000]*$")

#: FINAL_PARTICLES as strings, and CLOSING_MARKS as a set, for :class:`PhraseEnding`.
_FINAL_PARTICLES = tuple(FINAL_PARTICLES.split("|"))
_CLOSING_MARKS = frozenset(CLOSING_MARKS)


def _particle_tail_starts(text: str, end: int) -> tuple[int, ...]:
    """Every position from which ``text[:end]`` is only final particles, then only closing marks.

    Several ending tables ask this of the same sentence one after the other (sufficient, decisive comment,
    not-procedure end): the last answer is kept and given again for the same text and end."""
    last = _last_tail_starts[0]
    if last[1] == end and last[0] == text:
        return last[2]
    found = tuple(_tail_starts(text, end))
    _last_tail_starts[0] = (text, end, found)
    return found


_last_tail_starts: list = [("", -1, ())]  # one (text, end, answer), replaced whole (no torn read across threads)


def _is_closing(ch: str) -> bool:
    """A closing mark of CLOSING_MARKS, or an emoji or other pictograph with its joiners (完成🎉, OK🙆‍♀️, 映える📸):
    casual writing closes a sentence with them as with ♪."""
    return ch in _CLOSING_MARKS or ch in "\u200d\ufe0f" or unicodedata.category(ch) == "So"


def _tail_starts(text: str, end: int) -> list[int]:
    start = end
    while start > 0 and _is_closing(text[start - 1]):
        start -= 1
    found = list(range(start, end + 1))  # inside the closing marks (an empty tail included)
    pending = list(found)
    while pending:  # step back over one more particle before a position already found
        position = pending.pop()
        if not text.endswith(_FINAL_PARTICLES, 0, position):
            continue  # no particle ends here (most positions): the loop below would add none
        for particle in _FINAL_PARTICLES:
            before = position - len(particle)
            if before >= 0 and text.startswith(particle, before) and before not in found:
                found.append(before)
                pending.append(before)
    return found


@dataclass(frozen=True)
class PhraseBook:
    directory: str
    tables: tuple[PhraseTable, ...]

    def __getitem__(self, name: str) -> PhraseTable:
        for table in self.tables:
            if table.name == name:
                return table
        raise KeyError(name)


def phrase_dir() -> Path:
    """``$KITCHEN_PLANNER_VOCAB/phrases`` when it exists, else the bundled tables."""
    own = default_vocab_dir() / "phrases"
    return own if own.is_dir() else REPOSITORY_ROOT / "vocab" / "phrases"


def load_phrases(directory: str | Path | None = None) -> PhraseBook:
    """Load and check every table of TABLE_MEANINGS from ``directory`` (default: :func:`phrase_dir`)."""
    directory = Path(directory) if directory is not None else phrase_dir()
    if not directory.is_dir():
        raise VocabularyError("the phrase table directory does not exist", path=str(directory), code="E220")
    stamps = tuple(sorted((p.name, p.stat().st_mtime_ns) for p in directory.glob("*.tsv")))
    return _cached_book(str(directory), stamps)


@functools.lru_cache(maxsize=4)
def _cached_book(directory: str, stamps: tuple) -> PhraseBook:
    """The checked tables, from the on-disk cache when their bytes and this module are unchanged."""
    from kitchen_planner.analysis.vocabulary import cached_derivation, content_digest, stamped_digest

    folder = Path(directory)
    tables = sorted(folder.glob("*.tsv"))

    def digest_of_bytes() -> str | None:
        try:
            parts = [directory, Path(__file__).read_bytes(), Path(vocab_tables.__file__).read_bytes()]
            for path in tables:
                parts += [path.name, path.read_bytes()]
            return content_digest(*parts)
        except OSError:
            return None  # unreadable: the uncached read reports it with its code

    digest = stamped_digest("phrases", [Path(__file__), Path(vocab_tables.__file__), *tables], directory,
                            digest_of_bytes)
    return cached_derivation("phrases", digest, lambda: _read_book(directory))


def _read_book(directory: str) -> PhraseBook:
    folder = Path(directory)
    known = set(TABLE_MEANINGS)
    for path in folder.glob("*.tsv"):
        if path.stem not in known:
            raise VocabularyError(f"unknown phrase table (known: {', '.join(sorted(known))})", path=str(path),
                                  code="E220")
    tables = []
    for name in TABLE_MEANINGS:
        path = folder / f"{name}.tsv"
        if not path.is_file():
            raise VocabularyError(f"missing phrase table {name}.tsv", path=str(folder), code="E220")
        tables.append(PhraseTable(name, str(path), _read_table(path, TABLE_MEANINGS[name])))
    return PhraseBook(directory, tuple(tables))


def _read_table(path: Path, meanings: tuple[str, ...]) -> tuple[PhraseRow, ...]:
    name = path.stem
    rows: list[PhraseRow] = []
    seen: dict[tuple[str, str], int] = {}
    for table_row in vocab_tables.read_table(path, COLUMNS).rows:  # E202: unreadable, header, number of cells
        number = table_row.line
        pattern, meaning, rule, example, source = (fold_width(cell) if i in (0, 3) else cell
                                                   for i, cell in enumerate(table_row.cells))
        if name in RESPELLING_TABLES:
            if len(meaning) != len(pattern) or meaning == pattern:
                raise VocabularyError(f"the respelling {meaning!r} must differ from {pattern!r} and have its length",
                                      path=str(path), line=number, code="E222")
        elif name in FREE_TABLES:
            if not meaning or meaning == pattern:
                raise VocabularyError(f"the meaning {meaning!r} must name a verb's headword other than the pattern",
                                      path=str(path), line=number, code="E222")
        elif meaning not in meanings:
            raise VocabularyError(f"meaning {meaning!r} is not one of {', '.join(meanings)}", path=str(path),
                                  line=number, code="E222")
        if not pattern or not example or not source or not rule:
            raise VocabularyError("pattern, rule, example and source must not be empty", path=str(path),
                                  line=number, code="E223")
        if name in LEMMA_TABLES:
            from kitchen_planner.analysis.morphology import tokenize
            contained = pattern in {m.key for m in tokenize(example)}
        else:
            contained = pattern in example
        if not contained:
            raise VocabularyError(f"the example {example!r} does not contain the pattern {pattern!r}",
                                  path=str(path), line=number, code="E223")
        if (pattern, meaning) in seen:
            raise VocabularyError(f"{pattern!r} ({meaning}) repeats line {seen[(pattern, meaning)]}",
                                  path=str(path), line=number, code="E224")
        seen[(pattern, meaning)] = number
        rows.append(PhraseRow(pattern, meaning, rule, example, source, number))
    return tuple(rows)


def default_phrases() -> PhraseBook:
    """The phrase tables in force (see :func:`phrase_dir`)."""
    return load_phrases()
