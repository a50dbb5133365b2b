"""Exclusions, session 11: sentence shapes whose reason the gold files of two or more development corpora (or the
spec) agree on, found among the exclusion errors of webstyle10/dev and the other development corpora (spec section
2, 3a rules 8, 9, 16).  The grouping of every error, and the shapes left alone as gold disagreements, are in
docs/analysis-exclusions-session11.md.

Every sentence here was written for these tests in the pattern (no recipe line copied).  Each block names its shape
and has negative cases beside the positive ones.
"""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))

from kitchen_planner.analysis import sequencing  # noqa: E402
from kitchen_planner.analysis.phrases import default_phrases  # noqa: E402
from kitchen_planner.types import Exclusion  # noqa: E402
from sentence_cases import second_sentence  # noqa: E402

_INGREDIENTS = ("テスト\n[材料]\n卵 2個\n塩 少々\n水 200ml\nじゃがいも 2個\n鶏もも肉 1枚\nキャベツ 1/4個\n"
                "砂糖 大さじ1\nしょうゆ 大さじ1\nみりん 大さじ1\n牛乳 100ml\nパセリ 少々\nえび 8尾\n")
_RECIPE = _INGREDIENTS + "[作り方]\n1. 鍋に水を入れる。{}\n"


def _sentence(sentence: str):
    return second_sentence(_RECIPE, sentence)


def _reason(sentence: str) -> Exclusion | None:
    return _sentence(sentence).excluded


# --------------------------------------------------------------------------
# The words that make a condition besides conditionals.tsv (vocab/phrases/condition_words.tsv) serve both the
# sequencer (a token あれ|ば, 場合, なら, or one ending in けれ|ば opens a condition) and the exclusion stage (a
# shortage's conditional, 少なくなったら, keeps a sentence only when it is the sentence's only condition).
CONDITION_WORDS = [
    ("パセリがあれば散らす。", Exclusion.CONDITIONAL),  # あれ|ば: an option (rule 8)
    ("味が薄ければ塩を足す。", Exclusion.CONDITIONAL),  # 薄けれ|ば: a judgement
    ("汁気が少なくなったら火を止める。", None),  # negative: a shortage alone is a temporal clause (spec section 2)
    ("汁気が少なくなって固い場合は、火を止める。", Exclusion.CONDITIONAL),  # 場合: another condition
    ("焦げそうなら火を止める。", Exclusion.CONDITIONAL),  # なら
]


@pytest.mark.parametrize("sentence, expected", CONDITION_WORDS)
def test_condition_words_open_a_condition(sentence, expected):
    assert _reason(sentence) is expected


def test_the_sequencers_marker_filter_is_read_from_the_condition_words_table():
    table = default_phrases()["condition_words"]
    assert {"あれ", "なけれ", "場合", "なら"} <= sequencing._OTHER_MARKERS
    assert sequencing._OTHER_MARKERS == {p.removesuffix("ば") for p in table.patterns("word")}
    assert set(sequencing._MARKER_ENDINGS) == {"ければ", "けれ"}


# --------------------------------------------------------------------------
# A wish that the text helps (参考になれば幸いです) is a comment only where it names nothing a reference points to
# (vocab/phrases/pointers.tsv: レシピ, ページ, 記事, リンク, 動画, こちら) and no link (spec 3a rule 16).
POINTERS = [
    ("参考になれば幸いです。", Exclusion.COMMENT),
    ("お役に立てれば幸いです。", Exclusion.COMMENT),
    ("下味のつけ方は前の記事を参考にしてください。", Exclusion.REFERENCE),  # negative: 記事 is pointed to
    ("包み方は動画を参考にしてね。", Exclusion.REFERENCE),
]


@pytest.mark.parametrize("sentence, expected", POINTERS)
def test_a_wish_to_help_is_a_comment_unless_it_points_somewhere(sentence, expected):
    assert _reason(sentence) is expected
