"""Nouns that no vocabulary table holds -> a code type, marked as inferred (issue 9, item 3).

A word is classified, in this order, by:

1. the tables themselves (not inferred);
2. the recipe's own ingredient list: the word is an ingredient's name, or the end or start of exactly one
   (むね肉 for 鶏むね肉), and takes its type;
3. its head: the longest ending listed in ``vocab/sources/heads.tsv`` (〜肉 F, 〜油 A, 〜鍋 E, 〜皿 U, ...), then
   the longest ending that a table knows (薄口しょうゆ ends in しょうゆ, A);
4. UniDic: a loanword common noun (語種 外, 普通名詞-一般, in katakana: ロマネスコ) is most likely a food in a
   recipe: F.  Native and Sino-Japanese nouns are not guessed (色, 味, 全体 are no foods).

The extractor can call :func:`infer_noun` for a noun run it matched to nothing; the result says how the
type was reached (``reason``) so the output can mark the code as inferred.
"""

from __future__ import annotations

import functools
import re
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

from kitchen_planner.analysis.morphology import tokenize_word
from kitchen_planner.analysis.textnorm import fold_width
from kitchen_planner.analysis.vocabulary import Vocabulary, surface_key
from kitchen_planner.errors import VocabularyError
from kitchen_planner.types import CodeType
from kitchen_planner.vocab_tables import read_table

#: Code types a noun can be inferred as (operations, heat levels and modifiers are never guessed).
NOUN_TYPES = (CodeType.E, CodeType.U, CodeType.T, CodeType.A, CodeType.F)
_FOOD_LIKE_GOSHU = ("外",)  # loanwords: native and Sino-Japanese common nouns are as often 色, 味, 全体
_KATAKANA = re.compile(r"^[\u30a0-\u30ffー・]+$")
NOT_THINGS = ("サ変可能", "副詞可能", "助数詞可能", "形状詞可能", "サ変形状詞可能")


@dataclass(frozen=True)
class Inference:
    """The type of one noun and how it was reached."""

    word: str
    code_type: CodeType
    inferred: bool  # False: a table holds the word
    reason: str  # "table F.tsv:12", "ingredient 鶏むね肉", "head 〜肉", "table ending しょうゆ", "UniDic common noun"
    entry_id: int = -1  # the table row's ID when not inferred


def infer_noun(word: str, vocabulary: Vocabulary, ingredients: Mapping[str, CodeType] | None = None,
               heads: tuple[tuple[str, CodeType], ...] | None = None) -> Inference | None:
    """The code type of ``word`` (a noun or noun compound as written), or None when nothing suggests one.

    ``ingredients`` maps the recipe's ingredient names to their types (the extractor's lexicon).
    """
    word = fold_width(word).strip()
    if not word:
        return None
    found = _by_table(word, vocabulary)
    if found is not None:
        return found
    found = _by_ingredients(word, ingredients or {})
    if found is not None:
        return found
    return _by_form(word, vocabulary, heads if heads is not None else default_heads())


# Steps 1, 3 and 4 depend on the word and the tables only: answered once per word (nouns such as 全体, 表面,
# 生地 recur from recipe to recipe); step 2 depends on the recipe.

@functools.lru_cache(maxsize=65536)
def _by_table(word: str, vocabulary: Vocabulary) -> Inference | None:
    for entry in vocabulary.lookup_word(word):
        if entry.type in NOUN_TYPES:
            return Inference(word, entry.type, False, f"table {entry.source}", entry.id)
    return None


@functools.lru_cache(maxsize=65536)
def _by_form(word: str, vocabulary: Vocabulary, heads: tuple[tuple[str, CodeType], ...]) -> Inference | None:
    for head, code_type in heads:
        if len(word) > len(head) and word.endswith(head):
            return Inference(word, code_type, True, f"head 〜{head}")
    found = _by_table_ending(word, vocabulary)
    if found is not None:
        return found
    return _by_part_of_speech(word)


def _by_ingredients(word: str, ingredients: Mapping[str, CodeType]) -> Inference | None:
    key = surface_key(word)
    matches = {}
    for name, code_type in ingredients.items():
        name_key = surface_key(name)
        if key == name_key:
            return Inference(word, code_type, True, f"ingredient {name}")
        if len(key) >= 2 and (name_key.endswith(key) or name_key.startswith(key)):
            matches[name] = code_type
    if len(matches) == 1:
        name, code_type = next(iter(matches.items()))
        return Inference(word, code_type, True, f"ingredient {name}")
    return None


def _by_table_ending(word: str, vocabulary: Vocabulary) -> Inference | None:
    morphemes = tokenize_word(word)
    for start in range(1, len(morphemes)):
        ending = "".join(m.surface for m in morphemes[start:])
        for entry in vocabulary.lookup_word(ending):
            if entry.type in NOUN_TYPES:
                return Inference(word, entry.type, True, f"table ending {ending} ({entry.source})")
    return None


def _by_part_of_speech(word: str) -> Inference | None:
    morphemes = tokenize_word(word)
    if not morphemes or any(m.pos1 not in ("名詞", "接頭辞", "接尾辞") for m in morphemes):
        return None
    last = morphemes[-1]
    if last.pos1 != "名詞" or last.pos2 != "普通名詞" or last.pos3 in NOT_THINGS:
        return None
    if _goshu(last.surface) not in _FOOD_LIKE_GOSHU or not _KATAKANA.match(word):
        return None
    return Inference(word, CodeType.F, True, "UniDic loanword common noun")


@functools.lru_cache(maxsize=4096)
def _goshu(surface: str) -> str:
    """UniDic's word type (語種) of a one-token word: 和 native, 漢 Sino-Japanese, 外 loan, 混 mixed."""
    from kitchen_planner.analysis.morphology import _tagger

    nodes = _tagger()(surface)
    return getattr(nodes[0].feature, "goshu", "") or "" if len(nodes) == 1 else ""


def read_heads(path: str | Path) -> tuple[tuple[str, CodeType], ...]:
    """The head table (head, type, example), longest head first; E2xx errors name file and line (E202 a
    malformed row, E211 a head listed twice)."""
    path = Path(path)
    heads: list[tuple[str, CodeType]] = []
    numbers: list[int] = []  # the line of each head
    for row in read_table(path, ("head", "type", "example")).rows:  # E202: unreadable, header, number of cells
        number, cells = row.line, row.cells
        if not cells[0] or cells[1] not in {t.value for t in NOUN_TYPES}:
            raise VocabularyError("a head row is head, a type of E U T A F, and an example", path=str(path),
                                  line=number, code="E202")
        earlier = next((n for n, (h, _) in zip(numbers, heads) if h == cells[0]), None)
        if earlier is not None:
            raise VocabularyError(f"the head {cells[0]!r} is already listed on line {earlier}; a head has one row",
                                  path=str(path), line=number, code="E211")
        heads.append((cells[0], CodeType(cells[1])))
        numbers.append(number)
    return tuple(sorted(heads, key=lambda h: -len(h[0])))


@functools.lru_cache(maxsize=1)
def default_heads() -> tuple[tuple[str, CodeType], ...]:
    from kitchen_planner.paths import REPOSITORY_ROOT

    return read_heads(REPOSITORY_ROOT / "vocab" / "sources" / "heads.tsv")
