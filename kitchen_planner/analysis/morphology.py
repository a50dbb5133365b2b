"""fugashi + UniDic (unidic-lite) -> Morpheme tuples.

fugashi reads a node's features lazily from memory that the next parse
reuses, so every field is copied into a :class:`Morpheme` inside the parse
call (house style, item 1).
"""

from __future__ import annotations

import functools
import threading

from kitchen_planner.analysis.fastvalues import builder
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


#: (surface, raw feature string) -> a Morpheme's ``__dict__`` for that reading (start and end 0): the fields that
#: do not depend on the position, in field order, copied for each token.
_FIELDS: dict[tuple[str, str], dict] = {}
_FIELDS_LIMIT = 200_000  # distinct token readings kept (a few tens of MB at most); then started afresh
_new, _set_dict = object.__new__, object.__setattr__
_morpheme = builder(Morpheme)  # the template of a reading's fields (one per reading, not per token)


def _fields(surface: str, node) -> dict:
    """The position-free ``__dict__`` of one node's Morpheme (key, lemma, pos1-3, conjugation type and form,
    reading).  Parsing a node's features costs more than the whole parse, and a text repeats few readings: each
    is parsed once a process."""
    raw = node.feature_raw
    found = _FIELDS.get((surface, raw))
    if found is None:
        feature = node.feature
        lemma = getattr(feature, "lemma", None) or ""
        written_base = getattr(feature, "orthBase", None) or ""
        found = _morpheme(surface, lemma_key(lemma, surface, written_base), lemma, feature.pos1 or "",
                          feature.pos2 or "", feature.pos3 or "", feature.cType or "", feature.cForm or "",
                          getattr(feature, "kana", None) or "", 0, 0).__dict__
        if len(_FIELDS) >= _FIELDS_LIMIT:
            _FIELDS.clear()
        _FIELDS[(surface, raw)] = found
    return found


def tokenize(text: str, offset: int = 0) -> tuple[Morpheme, ...]:
    """Tokenise one sentence; offsets index ``text``, plus ``offset`` (the text's place in a longer one)."""
    result = []
    position = 0
    fields_of = _FIELDS.get
    for node in _tagger()(text):
        surface = node.surface
        start = text.find(surface, position) if surface else position
        if start < 0:
            start = position
        position = start + len(surface)
        # The reading's fields copied (a dict copy in C), then the two positional ones: the same value as
        # Morpheme(...), without a call per field.
        fields = (fields_of((surface, node.feature_raw)) or _fields(surface, node)).copy()
        fields["start"] = start + offset
        fields["end"] = position + offset
        morpheme = _new(Morpheme)
        _set_dict(morpheme, "__dict__", fields)
        result.append(morpheme)
    return tuple(result)


@functools.lru_cache(maxsize=65536)
def tokenize_word(word: str) -> tuple[Morpheme, ...]:
    """Tokenise a short dictionary word or ingredient name, cached (the values are immutable)."""
    return tokenize(word)


def word_keys(word: str) -> tuple[str, ...]:
    """The key sequence of a dictionary word, for building the matcher."""
    return tuple(m.key for m in tokenize_word(word))
