"""fugashi + UniDic (unidic-lite) -> Morpheme tuples.

fugashi reads a node's features lazily from memory that the next parse
reuses, so every field is copied into a :class:`Morpheme` inside the parse
call (house style, item 1).
"""

from __future__ import annotations

import functools
import threading

from kitchen_planner.errors import AnalysisError
from kitchen_planner.types import Morpheme

_local = threading.local()


def _tagger():
    tagger = getattr(_local, "tagger", None)
    if tagger is None:
        try:
            import fugashi
            tagger = fugashi.Tagger()
        except Exception as error:  # the dictionary is missing or broken
            raise AnalysisError(f"cannot start fugashi with UniDic: {error}; "
                                "install it with `pip install fugashi unidic-lite`", code="E301") from None
        _local.tagger = tagger
    return tagger


def kanji_in(text: str) -> set[str]:
    """The kanji of ``text`` (CJK unified ideographs and extension A)."""
    return {ch for ch in text if "\u4e00" <= ch <= "\u9fff" or "\u3400" <= ch <= "\u4dbf"}


def lemma_key(lemma: str | None, surface: str, written_base: str | None = None) -> str:
    """The matching key: the lemma without its loanword gloss, else the surface.

    UniDic merges some words under one lemma (揚げる and 上げる are both 上げる,
    炊く is 焚く): when the lemma shares no kanji with a kanji surface, the
    written dictionary form (orthBase: 揚げる) is the key instead.
    """
    if lemma and lemma != "*":
        key = lemma.split("-", 1)[0] if "-" in lemma and not lemma.startswith("-") else lemma
        surface_kanji = kanji_in(surface)
        if written_base and surface_kanji and not surface_kanji & kanji_in(key):
            key = written_base
    else:
        key = surface
    return key


def tokenize(text: str) -> tuple[Morpheme, ...]:
    """Tokenise one sentence; offsets index ``text``."""
    tagger = _tagger()
    result = []
    position = 0
    for node in tagger(text):
        surface = node.surface
        feature = node.feature
        start = text.find(surface, position) if surface else position
        if start < 0:
            start = position
        end = start + len(surface)
        position = end
        lemma = getattr(feature, "lemma", None) or ""
        written_base = getattr(feature, "orthBase", None) or ""
        result.append(Morpheme(
            surface=surface,
            key=lemma_key(lemma, surface, written_base),
            lemma=lemma,
            pos1=feature.pos1 or "",
            pos2=feature.pos2 or "",
            pos3=feature.pos3 or "",
            conj_type=feature.cType or "",
            conj_form=feature.cForm or "",
            reading=getattr(feature, "kana", None) or "",
            start=start,
            end=end,
        ))
    return tuple(result)


@functools.lru_cache(maxsize=65536)
def tokenize_word(word: str) -> tuple[Morpheme, ...]:
    """Tokenise a short dictionary word or ingredient name, cached (the values are immutable)."""
    return tokenize(word)


def word_keys(word: str) -> tuple[str, ...]:
    """The key sequence of a dictionary word, for building the matcher."""
    return tuple(m.key for m in tokenize_word(word))
