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


# --------------------------------------------------------------------------
# A rest of a stated length (10分置き, 5分置きます) and a cooling temporal clause after it (粗熱が取れたら, 冷めたら) are two
# rests: the wait for a state is not a restatement of the timed wait (devset 08 step 8, webstyle7 h02 step 7; spec 3a
# rules 13, 14). A cooling verb then its own state (冷まし、冷めたら; webstyle/frozen a02, a14) stays one rest, and so does
# a boil restated (沸かし、沸騰したら).

TIMED_REST_THEN_COOL = [
    ("火を止めて5分置き、粗熱が取れたら器に盛る。", [("heat_off", set()), ("rest", {"S:5分"}), ("rest", set()),
                                                 ("transfer", {"U:皿"})]),
    ("そのまま冷まし、冷めたら食べやすく切る。", [("rest", set()), ("cut", set())]),
    ("湯を沸かし、沸騰したら塩を入れる。", [("boil", {"A:湯"}), ("add", {"A:塩"})]),
]


@pytest.mark.parametrize("sentence, expected", TIMED_REST_THEN_COOL)
def test_timed_rest_then_cooling_clause_is_two_rests(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


def test_timed_rest_then_cooling_sentence_is_two_rests():
    """Across sentences too: 「…10分置く。」「冷めたら切る。」 keeps the second rest; 「…冷ます。」「冷めたら切る。」 does not."""
    from kitchen_planner.analysis.pipeline import analyze_text

    def operations(steps: str) -> list[str]:
        analysis = analyze_text("テスト\n[ingredients]\n卵 2個\n[steps]\n" + steps)
        return [t.operation for step in analysis.steps for t in step.tasks]

    assert operations("1. 卵をゆでて10分置く。\n2. 冷めたら殻をむく。\n") == ["parboil", "rest", "rest", "peel"]
    assert operations("1. 卵をゆでて冷ます。\n2. 冷めたら殻をむく。\n") == ["parboil", "rest", "peel"]


# --------------------------------------------------------------------------
# A katakana cookware word that ends a katakana compound noun done with する (キャッチボールをするように, キャッチボール
# するように; webstyle3 c07, webstyle9 e04) names the activity: no U:ボウル from ボール. ラップをする with no noun before
# it stays the sheet, and ボウル on its own stays the bowl.

ACTIVITY_COMPOUNDS = [
    ("両手でキャッチボールをするように空気を抜き、形を整える。", [("shape", set())]),
    ("手のひらでキャッチボールするように形を整える。", [("shape", set())]),
    ("ふんわりとラップをして冷蔵庫に入れる。", [("cover", {"U:ラップ", "S:ふんわり"}), ("add", {"E:冷蔵庫"})]),
    ("生地をボールに入れる。", [("add", {"F:生地", "U:ボウル"})]),
]


@pytest.mark.parametrize("sentence, expected", ACTIVITY_COMPOUNDS)
def test_cookware_word_inside_an_activity_compound(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# A topic divided into parts listed with と…に (卵は黄身と白身に分けて、それぞれ…; webstyle/dev a12; 白菜は芯と葉に分けて、
# 芯は…; webstyle7 h07) is those parts now: the whole is not the next operation's object. A topic that an unlisted verb
# leaves whole stays the next operation's (玉ねぎは根元を残して…切る), and so does one a single part guides (しいたけは
# 軸に沿って切る).

DIVIDED_TOPIC = [
    ("卵は黄身と白身に分けて、それぞれボウルに入れる。", [("add", {"U:ボウル"})]),
    ("キャベツは芯と葉に分けて、芯は薄切りにする。", [("cut", set())]),
    ("玉ねぎは根元を残してくし形切りにする。", [("cut", {"F:玉ねぎ"})]),
    ("キャベツは芯を残してざく切りにする。", [("cut", {"F:キャベツ"})]),
    ("しいたけは軸に沿って切る。", [("cut", {"F:しいたけ"})]),
]


@pytest.mark.parametrize("sentence, expected", DIVIDED_TOPIC)
def test_topic_divided_into_parts_is_not_carried(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# A verb before a sentence-final こと (洗剤で洗うこと。: the school-handout voice, webstyle9 e03 and e07) is the sentence's
# final verb, and takes the topic that a time clause passed on (まな板と包丁は、…使う前に…洗うこと). 火を止めたことを確認する
# (こと as an object) is no final こと. A compound adjective 〜やすい before a reason particle (脂が出やすいので) ends a
# reason clause, whose が-subject is not coded on the main verb (a は-topic is: 卵は焦げやすいので、弱火で焼く);
# 食べやすい大きさ still describes its noun.

FINAL_KOTO = [
    ("使ったまな板と包丁は、次に使う前に洗剤で洗うこと。", [("wash", {"U:まな板", "T:包丁"})]),
    ("脂が出やすいので、豚肉は弱火で焼くこと。", [("bake", {"F:豚肉", "C:low"})]),
    ("卵は焦げやすいので、弱火で焼く。", [("bake", {"F:卵", "C:low"})]),  # a topic spans the reason and the main clause
    ("豚肉を食べやすい大きさに切る。", [("cut", {"F:豚肉"})]),
    ("火を止めたことを確かめる。", [("heat_off", set())]),
]


@pytest.mark.parametrize("sentence, expected", FINAL_KOTO)
def test_sentence_final_koto_and_reason_adjective(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# A skim done while the operation goes on (アクが出たらすくう) leaves that operation the one instructed last: the next
# step's temporal clause of it restates it (「…20分ゆでる。」「アクをすくい取る。」「ゆで上がったら火を止める」 is one
# parboil; webstyle/frozen a02, webstyle6 b05 with 煮る/煮えたら; spec 3a rule 13). Another operation between (切る) still
# makes the temporal clause a task of its own.

def _operations(steps: str) -> list[str]:
    from kitchen_planner.analysis.pipeline import analyze_text

    analysis = analyze_text("テスト\n[ingredients]\n豚肉 200g\n[steps]\n" + steps)
    return [t.operation for step in analysis.steps for t in step.tasks]


def test_skim_in_between_keeps_the_restatement():
    assert _operations("1. 豚肉を20分ゆでる。途中でアクが出たら、お玉ですくい取る。\n2. ゆで上がったら火を止める。\n") == \
        ["parboil", "skim", "heat_off"]


def test_another_operation_in_between_keeps_the_temporal_task():
    assert _operations("1. 豚肉を20分ゆでる。ねぎを切る。\n2. ゆで上がったら火を止める。\n") == \
        ["parboil", "cut", "parboil", "heat_off"]


# --------------------------------------------------------------------------
# A を-food before a kept-state clause with its own subject (枝豆を[塩がついたまま]入れる; webstyle9 g07) is the main
# verb's object: the state is the subject's. With no subject and no own を-object the clause keeps nothing for the
# next verb (ラップをしたまま置く), and a を-food before the clause's own を-object is the next verb's as before.

KEPT_STATE_SUBJECT = [
    ("じゃがいもを皮がついたまま鍋に入れる。", [("add", {"F:じゃがいも", "E:鍋"})]),
    ("キャベツを芯をつけたまま切る。", [("cut", {"F:キャベツ"})]),
    ("ラップをしたまま5分置く。", [("rest", {"S:5分"})]),
]


@pytest.mark.parametrize("sentence, expected", KEPT_STATE_SUBJECT)
def test_food_before_a_kept_state_with_its_own_subject(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected
