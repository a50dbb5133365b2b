"""Patterns of real recipe pages that the session-7 blind corpus (webstyle7, opened for development in session 8)
showed the analysis missing: one named pattern per block, each backed by a vocab row or a small rule, with
positive and negative cases side by side.

Every sentence here was written for these tests; the corpus only showed which class of writing to look for.
"""

from __future__ import annotations

import pytest

from tests.test_stage_tables import reason_of, stages, tasks_of  # noqa: F401 (a fixture)

# --------------------------------------------------------------------------
# Verbs outside spec section 3 that mean exactly a listed operation (spec 3a rule 15), chefs' and home cooks'
# words: 煮切る (boil off the alcohol: (アルコールを) 飛ばす, boil; V row 712, also written 煮切ります, which
# UniDic splits into 煮 + 切り), くり抜く (hollow out the calyx or core: trim; V row 713), 握る/にぎる (press rice
# into a ball: shape; V row 714), しごき出す/押し出す (squeeze out of a skin or a tube: 取り出す, transfer; V row
# 715, where the second verb decides as in かき出す), 調える/ととのえる with a seasoning as its means (味を調える with
# 味 left out: season; V row 717). Negatives: 煮て切る stays two verbs, 形を整える stays shape.

SYNONYMS_OF_LISTED_OPERATIONS = [
    ("みりんを1分ほど煮切ります。", [("boil", {"A:みりん", "S:1分"})]),
    ("酒を煮切って冷ます。", [("boil", {"A:酒"}), ("rest", set())]),
    ("肉を煮て切る。", [("simmer", {"F:肉"}), ("cut", set())]),
    ("ピーマンは種をくり抜く。", [("trim", {"F:ピーマン"})]),
    ("ご飯を三角ににぎる。", [("shape", {"F:ご飯"})]),
    ("たらこの中身をスプーンでしごき出す。", [("transfer", {"F:たらこ", "T:スプーン"})]),
    ("塩、こしょうでととのえる。", [("season", {"A:塩", "A:こしょう"})]),
    ("手で形を整える。", [("shape", set())]),
]


@pytest.mark.parametrize("sentence, expected", SYNONYMS_OF_LISTED_OPERATIONS)
def test_synonyms_of_listed_operations(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# 水で流す is rinsing (洗い流す, wash; V row 716, with water named in the clause), not pouring; 型に流す, with no
# water, stays pour.

RINSING = [
    ("トマトは流水で流し、水気を拭く。", [("wash", {"F:トマト", "A:流水"}), ("wipe", set())]),
    ("生地を型に流す。", [("pour", {"F:生地", "U:型"})]),
]


@pytest.mark.parametrize("sentence, expected", RINSING)
def test_flushing_with_water_is_wash(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# Fanning the rice: うちわ is a hand tool (spec section 1 T; T row 44); in a clause whose verb (あおぐ) is in no
# table it goes to the next task (rule 5).

def test_a_fan_is_a_tool_of_the_next_task(stages):
    assert tasks_of(stages, "うちわであおぎながら冷ます。") == [("rest", {"T:うちわ"})]


# --------------------------------------------------------------------------
# Days as a duration (spec 3a rule 7; S row 104): pickles and drinks rest in the fridge for 1日, 2〜3日; with the
# duration, 置く is rest (rule 11). Negative: 置く with only a place stays transfer.

DAYS = [
    ("冷蔵庫で1日以上置く。", [("rest", {"E:冷蔵庫", "S:1日"})]),
    ("保存容器に入れて冷蔵庫で2日置く。", [("add", {"U:タッパー"}), ("rest", {"E:冷蔵庫", "S:2日"})]),
    ("皿に置く。", [("transfer", {"U:皿"})]),
]


@pytest.mark.parametrize("sentence, expected", DAYS)
def test_days_are_a_duration(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# A verb stem before 終わり is a compound noun (巻き終わり, 包み終わり: the end of the roll), no operation
# (vocab/phrases/clause_endings.tsv, modifier). Negative: 巻く itself before it stays wrap.

ROLL_ENDS = [
    ("巻き終わりを下にして器に並べる。", [("transfer", {"U:皿"})]),
    ("包み終わりを下にして置く。", [("transfer", set())]),
    ("くるくると巻き、巻き終わりを下にして置く。", [("wrap", {"S:くるくる"}), ("transfer", set())]),
]


@pytest.mark.parametrize("sentence, expected", ROLL_ENDS)
def test_the_end_of_a_roll_is_no_operation(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# A verb before ほうが/方が is compared (小さめに切るほうが…やすい: doing it so is better), a remark about the act,
# no instruction (vocab/phrases/clause_endings.tsv, nominal; the verb may be an operation, 握る since V row 714).
# Negative: the same verb as the instruction keeps its task.

COMPARED_ACTS = [
    ("肉は小さめに切るほうが火が通りやすい。", []),
    ("ご飯は小さめに握る方が食べやすい。", []),
    ("肉は小さめに切る。", [("cut", {"F:肉"})]),
]


@pytest.mark.parametrize("sentence, expected", COMPARED_ACTS)
def test_a_verb_before_hou_ga_is_compared_not_instructed(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected
