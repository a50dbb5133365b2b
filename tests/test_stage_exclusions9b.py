"""Exclusions, session 9 (second pass): sentence shapes seen on webstyle9/dev (school handouts, transcribed
classes, Q&A answers, local-government pages) that decide whether and why a sentence is left out (spec section 2,
3a rules 1, 8, 9).

Every sentence here was written for these tests; the corpus only showed which shape of sentence to look for.  Each
block names its shape and has negative cases beside the positive ones.
"""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))

from kitchen_planner.analysis.pipeline import analyze_text  # noqa: E402
from kitchen_planner.types import Exclusion  # noqa: E402
from sentence_cases import second_sentence  # noqa: E402

_INGREDIENTS = ("テスト\n[材料]\n卵 2個\n塩 少々\n水 200ml\nじゃがいも 2個\n鶏もも肉 1枚\nキャベツ 1/4個\n"
                "砂糖 大さじ1\n")
_RECIPE = _INGREDIENTS + "[作り方]\n1. 鍋に水を入れる。{}\n"


def _reason(sentence: str) -> Exclusion | None:
    return second_sentence(_RECIPE, sentence).excluded


def _first_step(step_text: str):
    return analyze_text(_INGREDIENTS + "[作り方]\n" + step_text + "\n").steps[0].sentences


# --------------------------------------------------------------------------
# A clock time opening a transcribed step (「[03:10] …」, a stream's archive) says where the video is: like a step
# number it is no sentence and no heading (rules 1, 9); a title in the same brackets is still a heading.

def test_a_timestamp_opening_a_step_is_no_heading():
    sentences = _first_step("[03:10] じゃがいもは皮をむいて、一口大に切ってください。")
    assert [s.excluded for s in sentences] == [None]
    assert [t.operation for t in sentences[0].tasks] == ["peel", "cut"]
    assert "03:10" not in sentences[0].text


def test_a_bracketed_title_is_still_a_heading():
    sentences = _first_step("[下ごしらえ] じゃがいもは皮をむいて、一口大に切ってください。")
    assert sentences[0].excluded is Exclusion.NOT_PROCEDURE
    assert [t.operation for t in sentences[1].tasks] == ["peel", "cut"]
