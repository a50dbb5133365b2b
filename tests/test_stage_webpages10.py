"""Error classes that the development corpora share (session 10): each block serves a pattern seen in two or more
corpora, with positive and negative cases side by side (docs/analysis-errors-session10.md gives the classes, their
counts, where each occurs, and the gold files that disagree).

Every sentence here was written for these tests; the corpora only showed which class of writing to look for.
"""

from __future__ import annotations

import pytest

from tests.test_stage_tables import stages, tasks_of  # noqa: F401 (a fixture)

# --------------------------------------------------------------------------
# The を-object of a manner clause 〜ように stays in it (spec 3a rules 2b, 5): a listed operation used as an image of the
# motion (白身を切るように溶く, 粉を切るように混ぜる; webstyle6 c04, m04, webstyle8 b03, webstyle9 q04), a negated
# transitive verb (卵をくずさないように混ぜる: what not to harm; webstyle5 n07), or an unlisted verb when the main
# clause names its own を-object (ご飯を押さえつけるように、卵とご飯を混ぜる; webstyle9 l05). The object of an
# unlisted verb with none after it is the main verb's (4をすべらせるようにのせる; webstyle/dev a20), as is one that
# an argument of the main verb parts from the clause (豚肉をトングで重ならないように並べる) or that an intransitive
# negated verb cannot take (豚肉を重ならないように並べる; webstyle/frozen b03). A topic stays the main verb's.

MANNER_CLAUSE_OBJECTS = [
    ("白身を切るように菜箸で溶きほぐす。", [("mix", {"T:菜箸"})]),
    ("菜箸で粉を切るようにさっくり混ぜる。", [("mix", {"T:菜箸", "S:さっくり"})]),
    ("卵を大きくくずさないように、ヘラでやさしく混ぜる。", [("mix", {"T:ヘラ", "S:優しく"})]),
    ("ヘラで玉ねぎを押さえつけるように、玉ねぎと豚肉を炒める。", [("stir_fry", {"T:ヘラ", "F:玉ねぎ", "F:豚肉"})]),
    # negatives: the object is the main verb's
    ("2をフライパンからすべらせるようにのせる。", [("transfer", {"F:@2", "E:フライパン"})]),
    ("豚肉を重ならないように並べる。", [("transfer", {"F:豚肉"})]),
    ("豚肉をトングで重ならないように並べる。", [("transfer", {"F:豚肉", "T:トング"})]),
    ("卵は白身を切るように溶く。", [("mix", {"F:卵"})]),
]


@pytest.mark.parametrize("sentence, expected", MANNER_CLAUSE_OBJECTS)
def test_manner_clause_keeps_its_object(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected
