"""Session 12's speed shortcuts give the answers of the slower code they replace.

- ``morphology.token_at`` (the one token at a character, the others not built) is the token of ``tokenize``
  that covers that character, at every character of real-style sentences;
- ``fold_historical_kana`` tries a respelling before reading the text as written, and ``kanji_for_kana_ni``
  reads the written token alone: both give what the written-first order of the session's first version gives
  (that order is copied below as the reference);
- ``reading_spellings`` is cached per row: the cached answer is the computed one.
"""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from kitchen_planner.analysis import variants  # noqa: E402
from kitchen_planner.analysis.morphology import reading_spellings, token_at, tokenize  # noqa: E402
from kitchen_planner.analysis.pipeline import load_default_vocabulary  # noqa: E402
from kitchen_planner.types import CodeType  # noqa: E402

# The test's own sentences: old kana after kanji and in adverbs, ほど after units, kana に at a clause start,
# wakachi spaces, brackets and symbols.
_SENTENCES = (
    "大根を洗ひ、皮をむく。", "味を調へて火を止める。", "三分ほど煮て、十秒ほど置く。", "玉葱を切つて炒める。",
    "時間がたつと固くなる。", "ぷつぷつと泡が出たら、さつと混ぜる。", "まつたけを焼く。", "塩で味を補ふ。",
    "鍋へ入れ、合はせ調味料を加へる。", "、にたったら火を弱める。", "2分にる。", "にんじんを10分にする。",
    "なべに あぶらを いれて 12ふん やきます。", "（お好みで）ねぎ ★ 2本を【A】に加える", "",
)


def _covering(tokens, position):
    return next((t for t in tokens if t.start <= position < t.end), None)


@pytest.mark.parametrize("text", _SENTENCES)
def test_token_at_is_the_covering_token_of_tokenize(text):
    tokens = tokenize(text)
    for position in range(len(text) + 1):
        assert token_at(text, position) == _covering(tokens, position), (text, position)


def _fold_written_first(text: str) -> str:
    """fold_historical_kana as robust12 wrote it: the text as written tokenised first, every candidate after."""
    if "ゝ" in text or "ゞ" in text:
        text = variants._ITERATION.sub(
            lambda m: m.group(1) + (m.group(1) if m.group(2) == "ゝ" else variants._voiced(m.group(1))), text)
    text = text.translate(variants._ALWAYS_MODERN)
    found = [m.start() for m in variants._OLD_KANA.finditer(text)]
    if not found:
        return text
    tokens = tokenize(text)
    for position in found:
        old = text[position]
        written = _covering(tokens, position)
        if old == "つ":
            if written is not None and written.start < position and written.end > position + 1:
                continue
            if written is not None and written.pos1 == "動詞" and written.end == position + 1 and \
                    written.conj_form.startswith(("終止形", "連体形")) and text[position + 1:position + 2] == "と":
                continue
            if position >= 3 and text[position - 3:position - 1] == text[position - 1:position + 1]:
                continue
        elif written is not None and written.pos1 in variants._WORD_CLASSES and written.start < position:
            continue
        candidate = text[:position] + variants._MODERN_KANA[old] + text[position + 1:]
        respelled = tokenize(candidate)
        word = _covering(respelled, position)
        if word is not None and word.pos1 in variants._WORD_CLASSES and word.start < position:
            text, tokens = candidate, respelled
    return text


def _ni_written_first(text: str) -> str:
    """kanji_for_kana_ni as robust12 wrote it: the whole text tokenised once, the written token taken from it."""
    found = [m.start() for m in variants._BEFORE_CLAUSE_NI.finditer(text)] if "に" in text else []
    if not found:
        return text
    tokens = tokenize(text)
    for position in found:
        if text.startswith(variants._AFTER_PARTICLE_NI, position + 1):
            continue
        written = _covering(tokens, position)
        if written is None or written.start != position or \
                written.pos1 not in ("助詞", "助動詞") and not written.lemma.startswith("煮"):
            continue
        candidate = text[:position] + "煮" + text[position + 1:]
        respelled = tokenize(candidate)
        verb = _covering(respelled, position)
        if verb is None or verb.start != position or verb.pos1 != "動詞" or not verb.lemma.startswith("煮"):
            continue
        after = _covering(respelled, verb.end)
        if verb.end - verb.start >= 2 or after is not None and (after.pos1 == "助動詞" or after.surface in ("て", "で")):
            text, tokens = candidate, respelled
    return text


def test_old_kana_and_kana_ni_equal_the_written_first_order():
    changed = 0
    for text in _SENTENCES + ("洗ひ、調へ、切つて、さつと、やゝ、くゞる。", "、にこんで、にたたせる。"):
        folded = variants.fold_historical_kana(text)
        assert folded == _fold_written_first(text), text
        assert variants.kanji_for_kana_ni(folded) == _ni_written_first(folded), folded
        changed += folded != text or variants.kanji_for_kana_ni(folded) != folded
    assert changed >= 3  # the sentences exercise respellings that are taken, not only ones passed over


def test_reading_spellings_cached_equals_computed():
    vocabulary = load_default_vocabulary()
    for code_type in (CodeType.V, CodeType.U, CodeType.S):
        for entry in vocabulary.entries(code_type):
            assert reading_spellings(entry) == reading_spellings.__wrapped__(entry), entry.word
