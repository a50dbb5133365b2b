"""Patterns of real recipe pages that the session-9 blind corpus (webstyle9: a school 家庭科 handout, live cooking-class
transcripts, Q&A forum answers, local-government 郷土料理 pages; opened for development in session 9) showed the
analysis missing: one named pattern per block, each backed by a vocab row or a small rule, with positive and negative
cases side by side (docs/analysis-errors-webstyle9.md gives the error classes, their counts and where else they occur).

Every sentence here was written for these tests; the corpus only showed which class of writing to look for.
"""

from __future__ import annotations

import pytest

from tests.test_stage_tables import stages, tasks_of  # noqa: F401 (a fixture)

# --------------------------------------------------------------------------
# Cloths and mats typed by use (spec section 1; sheets.tsv rows ふきん, ぬれぶきん (kind fabric), 巻きす (sheet)): a
# fabric cloth or a rolling mat that wraps, covers or lines something is U; a cloth that wipes, or that a hot pan is
# set on, stays T, and a paper cloth that wraps a food to blot it stays T.

CLOTHS_BY_USE = [
    ("ふきんで包んだふたをして、弱火で10分蒸す。", [("wrap", {"U:ふきん"}), ("cover", set()),
                                                   ("steam", {"C:low", "S:10分"})]),
    ("鍋の底にふきんを敷いて、器を並べる。", [("transfer", {"E:鍋", "U:ふきん"}), ("transfer", {"U:皿"})]),
    ("巻きすで包んで、形を整える。", [("wrap", {"U:巻きす"}), ("shape", set())]),
    ("ふきんでテーブルを拭く。", [("wipe", {"T:ふきん"})]),
    ("ぬれぶきんの上にフライパンを置く。", [("transfer", {"T:ぬれぶきん", "E:フライパン"})]),
    ("豆腐をキッチンペーパーで包む。", [("wrap", {"F:豆腐", "T:キッチンペーパー"})]),
]


@pytest.mark.parametrize("sentence, expected", CLOTHS_BY_USE)
def test_cloths_and_mats_are_typed_by_use(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected
