"""Verbs written in kana that UniDic reads as a homophone the V table lacks (spec section 1: a word is matched on
its dictionary form, whatever its script).

A recipe for children writes 加える as くわえる; UniDic gives that the lemma 銜える (to hold in the mouth), a word
of the same reading that no table holds, so the key match finds nothing.  The verb meant is the V table's verb
whose dictionary form reads the same: :func:`homophone_verbs` finds it by reading.  Only a verb that no key
matched is read so (あげる's lemma 上げる is in the table and keeps its own senses), and a reading that two
operations share is no answer (the reading alone cannot choose).
"""

from __future__ import annotations

from kitchen_planner.analysis.morphology import is_hiragana_only, kana_spelling
from kitchen_planner.types import CodeType, Morpheme, VocabEntry

_INDEXES: dict[int, tuple[object, dict[str, tuple[VocabEntry, ...]]]] = {}


def _is_kana(text: str) -> bool:
    return bool(text) and is_hiragana_only(text)


def _reading_index(vocabulary) -> dict[str, tuple[VocabEntry, ...]]:
    """V entries by the hiragana reading of each written form (kana forms as written), made once per vocabulary."""
    kept = _INDEXES.get(id(vocabulary))
    if kept is not None and kept[0] is vocabulary:
        return kept[1]
    index: dict[str, list[VocabEntry]] = {}
    for entry in vocabulary.entries(CodeType.V):
        for form in (entry.word, *entry.variants):
            reading = form if _is_kana(form) else kana_spelling(form)
            if reading and _is_kana(reading):
                bucket = index.setdefault(reading, [])
                if entry not in bucket:
                    bucket.append(entry)
    frozen = {reading: tuple(entries) for reading, entries in index.items()}
    _INDEXES[id(vocabulary)] = (vocabulary, frozen)
    return frozen


def homophone_verbs(vocabulary, morpheme: Morpheme) -> tuple[VocabEntry, ...]:
    """The V entries a kana verb token means when UniDic's lemma for it is a homophone (くわえ, lemma 銜える: 加える).

    Empty unless the token is a verb written in kana whose lemma has a kanji and is in no V row, and the V forms
    reading like that lemma name one operation.
    """
    if morpheme.pos1 != "動詞" or not _is_kana(morpheme.surface) or not morpheme.lemma or _is_kana(morpheme.lemma):
        return ()
    if any(entry.type == CodeType.V for entry in vocabulary.lookup_word(morpheme.key)):
        return ()  # UniDic's lemma is a V table verb: the extractor chose not to read it here (つぶせる, potential)
    entries = _reading_index(vocabulary).get(kana_spelling(morpheme.lemma), ())
    if len({entry.attribute("operation") or entry.word for entry in entries}) != 1:
        return ()
    return entries
