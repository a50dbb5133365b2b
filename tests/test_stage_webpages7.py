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


# --------------------------------------------------------------------------
# A verbless duration after a て-form operation, set off by 、 (「加えて2分、…」): the elided verb is that
# operation's, so the duration is its own (rule 4; webstyle6 NOTES 10). Negatives: without the comma the duration
# belongs to the verb after it.

DURATIONS_AFTER_A_CHAIN = [
    ("豆腐を加えて2分、最後にねぎをのせる。", [("add", {"F:豆腐", "S:2分"}), ("transfer", {"F:玉ねぎ"})]),
    ("玉ねぎを加えて3分ほど、さらに肉を加える。", [("add", {"F:玉ねぎ", "S:3分"}), ("add", {"F:肉"})]),
    ("肉を加えて2分煮る。", [("add", {"F:肉"}), ("simmer", {"S:2分"})]),
]


@pytest.mark.parametrize("sentence, expected", DURATIONS_AFTER_A_CHAIN)
def test_a_duration_after_a_te_form_goes_with_it(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# A state kept (〜たまま, 〜た状態で; vocab/phrases/clause_endings.tsv, kept): ラップをしたまま置く keeps the wrap
# on, no cover now, and the wrap is no code of the rest (webstyle7 NOTES 10); 火から下ろした状態で is off the heat
# already. The sentence's topic and a を-food before the clause's own を-object stay for the next verb.
# Negative: ラップをして置く covers.

STATES_KEPT = [
    ("ラップをしたまま10分置く。", [("rest", {"S:10分"})]),
    ("火から下ろした状態で卵を加える。", [("add", {"F:卵"})]),
    ("キャベツは芯をつけたまま4等分に切る。", [("cut", {"F:キャベツ"})]),
    ("キャベツを芯をつけたまま切る。", [("cut", {"F:キャベツ"})]),
    ("ラップをして10分置く。", [("cover", {"U:ラップ"}), ("rest", {"S:10分"})]),
]


@pytest.mark.parametrize("sentence, expected", STATES_KEPT)
def test_a_state_kept_is_no_act(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# Compound adjectives (noun + 良い: 彩りよく, 色よく, バランスよく) are no S よく (spec 3a rule 7 codes よく as the
# degree of the act); よく on its own, or after a particle, stays S.

COMPOUND_ADJECTIVES = [
    ("具を彩りよくのせる。", [("transfer", {"F:具"})]),
    ("にんじんを色よくゆでる。", [("parboil", {"F:にんじん"})]),
    ("卵をよく混ぜる。", [("mix", {"F:卵", "S:よく"})]),
    ("水気をよく切る。", [("drain", {"S:よく"})]),
]


@pytest.mark.parametrize("sentence, expected", COMPOUND_ADJECTIVES)
def test_noun_plus_yoku_is_no_manner(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# Two を-phrases before a verb in no table (しゅうまいを間隔をあけて並べる): a clause has one を-object, so the first
# is the object of the operation after it. Negative: one を-phrase before such a verb stays its own (not coded,
# rule 2b).

DOUBLE_WO = [
    ("しゅうまいを間隔をあけて並べる。", [("transfer", {"F:焼売"})]),
    ("肉を少し持ち上げて下に油を流す。", [("pour", {"A:油"})]),
]


@pytest.mark.parametrize("sentence, expected", DOUBLE_WO)
def test_the_first_of_two_wo_objects_is_the_next_verbs(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# 取る with a destination of its own after a state clause (皮がむけたら氷水に取る: 取る into something, transfer,
# spec section 3): the state's subject (皮) is no object it removes. Negative: アクが出たら取る stays skim.

TAKEN_INTO = [
    ("皮がめくれたらすぐに氷水に取る。", [("transfer", {"A:氷水"})]),
    ("アクが出たら取る。", [("skim", set())]),
]


@pytest.mark.parametrize("sentence, expected", TAKEN_INTO)
def test_taken_into_a_liquid_is_transfer(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# Sound words of boiling with する in a temporal clause (ふつふつしてきたら, フツフツとしてきたら, ぐつぐつしてきたら) are
# 煮立ったら: boil (spec 3a rule 3; vocab/phrases/intransitive_verbs.tsv); the sound word is the verb, no S.
# Negatives: ぐつぐつ before a verb stays its manner; an until-clause is a state (webstyle7 NOTES 13).

BUBBLING = [
    ("煮汁がふつふつしてきたら肉を入れる。", [("boil", {"F:煮汁"}), ("add", {"F:肉"})]),
    ("フツフツとしてきたら弱火にする。", [("boil", set()), ("heat", {"C:low"})]),
    ("ぐつぐつ煮る。", [("simmer", {"S:グツグツ"})]),
    ("ふつふつするまで煮る。", [("simmer", set())]),
]


@pytest.mark.parametrize("sentence, expected", BUBBLING)
def test_bubbling_with_suru_is_boil(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# A division before a cut's shape (6等分のくし形に切る): the division qualifies the shape, one cut (as 4等分に切る).

def test_a_division_of_a_cut_shape_is_one_cut(stages):
    assert tasks_of(stages, "トマトは6等分のくし形に切る。") == [("cut", {"F:トマト"})]
    assert tasks_of(stages, "4等分に切る。") == [("cut", set())]


# --------------------------------------------------------------------------
# Group-qualified names written as short mentions (Bのチーズとパン粉 for ピザ用チーズ, Aのビネガー、はちみつ、塩 for
# 白ワインビネガー): the named members only, each once (webstyle7 NOTES 3); a member is named by its full name or an
# ending of it that no other member's name ends with. Negative: the group alone stands for every member.

from kitchen_planner.analysis.pipeline import analyze_text  # noqa: E402

GROUPED_RECIPE = ("テスト\n[材料]\n玉ねぎ 1個\n【A】\n白ワインビネガー 大さじ2\nはちみつ 小さじ1\n塩 少々\n"
                  "オリーブオイル 大さじ3\n＜B＞\nピザ用チーズ 40g\nパン粉 大さじ2\n＜たれ＞\nしょうゆ 大さじ1\n"
                  "砂糖 小さじ1\n[作り方]\n1. {}\n")


def _step_tasks(step: str) -> list[tuple[str, list[str]]]:
    analysis = analyze_text(GROUPED_RECIPE.format(step), "grouped.txt")
    return [(t.operation, [f"{c.type.value}:{c.word}" for c in t.codes]) for t in analysis.steps[0].tasks]


GROUP_QUALIFIED = [
    ("ボウルにAのビネガー、はちみつ、塩を入れて混ぜる。",
     [("add", ["U:ボウル", "A:白ワインビネガー", "A:はちみつ", "A:塩"]), ("mix", [])]),
    ("Bのチーズとパン粉を散らす。", [("sprinkle", ["F:ピザ用チーズ", "F:パン粉"])]),
    ("Bを散らす。", [("sprinkle", ["F:ピザ用チーズ", "F:パン粉"])]),
]


@pytest.mark.parametrize("step, expected", GROUP_QUALIFIED)
def test_members_named_after_a_group_by_a_short_mention(step, expected):
    assert _step_tasks(step) == expected


# --------------------------------------------------------------------------
# A group named in its brackets in a step (＜たれ＞の材料を合わせる, as the ingredient list writes it): the bracketed
# name and its tail (の材料, group_tails.tsv) are the group, no other food (材料 is no 食材 of its own).

def test_a_bracketed_group_name_with_its_tail_is_the_group():
    assert _step_tasks("鍋に＜たれ＞の材料を入れる。") == [("add", ["E:鍋", "A:しょうゆ", "A:砂糖"])]


# --------------------------------------------------------------------------
# 絶えず (S row 46, a frequency like 時々, webstyle7 NOTES 16) is written as the verb 絶える and the negative ず: a code
# may end on ず. Negative: a verb in the negative (入れずに) stays no task.

ADVERBS_ENDING_IN_ZU = [
    ("木べらで絶えず混ぜる。", [("mix", {"T:木べら", "S:絶えず"})]),
    ("肉を入れずに焼く。", [("bake", set())]),
]


@pytest.mark.parametrize("sentence, expected", ADVERBS_ENDING_IN_ZU)
def test_taezu_is_an_s_adverb(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# A hypothetical act before a consequence given as a reason (強火で煮立てると分離するから、…; 一度に入れると固まるので、
# …; vocab/phrases/clause_endings.tsv, reason) explains the act after it: no task (webstyle7 NOTES 10,
# hypothetical 〜と clauses). Negatives: 〜てから is "after", and a state before ので leaves the acts after it.

REASONS = [
    ("強火で煮立てると牛乳が分離するから、弱火にする。", [("heat", {"C:low"})]),
    ("一度に入れると固まるので、少しずつ加える。", [("add", {"S:少しずつ"})]),
    ("一度に入れると固まるけん、少しずつ加えてな。", [("add", {"S:少しずつ"})]),
    ("肉を焼いてから、玉ねぎを加える。", [("bake", {"F:肉"}), ("add", {"F:玉ねぎ"})]),
    ("油がはねるので、ふたをして焼く。", [("cover", set()), ("bake", set())]),
]


@pytest.mark.parametrize("sentence, expected", REASONS)
def test_an_act_explained_by_a_reason_is_no_task(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# A verbal noun ending a sentence or clause with する left out (「レンジで1分加熱。」, webstyle7 NOTES 12): the verb
# with する (V rows 232, 262: microwave with the microwave named). Negatives: the noun before a particle
# (加熱時間は, 加熱が) is no act.

VERBAL_NOUNS = [
    ("ラップをしてレンジで1分加熱。", [("cover", {"U:ラップ"}), ("microwave", {"E:電子レンジ", "S:1分"})]),
    ("弱火で3分加熱、火を止める。", [("heat", {"C:low", "S:3分"}), ("heat_off", set())]),
    ("加熱時間は3分。", []),
    ("加熱が足りなければ10秒追加する。", []),
]


@pytest.mark.parametrize("sentence, expected", VERBAL_NOUNS)
def test_a_verbal_noun_without_suru_is_the_verb(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# 割れた is the intransitive 割れる (broken), which UniDic files under 割る's lemma: no crack
# (vocab/phrases/intransitive_forms.tsv). Negatives: every form of 割る stays crack.

BROKEN = [
    ("割れた豆を取り除く。", [("trim", {"F:豆"})]),
    ("卵を割る。", [("crack", {"F:卵"})]),
    ("卵を割ってほぐす。", [("crack", {"F:卵"}), ("mix", set())]),
    ("卵をボウルに割り入れる。", [("crack", {"F:卵", "U:ボウル"})]),
]


@pytest.mark.parametrize("sentence, expected", BROKEN)
def test_wareta_is_broken_not_crack(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# A relative clause of an intransitive result verb (ゆで上がったスパゲッティ, 炊き上がったご飯;
# vocab/phrases/intransitive_verbs.tsv) reports its operation like 〜たら (rule 14) and codes its head (rule 12);
# right after that operation it restates it and gives no task (rule 13, webstyle7 NOTES 9).

RESULT_RELATIVES = [
    ("ゆで上がったスパゲッティをフライパンに移す。",
     [("parboil", {"F:スパゲッティ"}), ("transfer", {"F:スパゲッティ", "E:フライパン"})]),
    ("パスタを茹で、ゆで上がったパスタをザルにあげる。", [("parboil", {"F:パスタ"}), ("drain", {"F:パスタ", "U:ザル"})]),
]


@pytest.mark.parametrize("sentence, expected", RESULT_RELATIVES)
def test_a_result_verb_in_a_relative_clause_reports_its_operation(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# 〜ている途中で (焼いてる途中で): a time within an act under way, like 〜ときに (vocab/phrases/clause_endings.tsv,
# time): no task of its own (spec 3a rule 2, webstyle7 NOTES 10). Negative: 途中で before an act keeps it.

WHILE_UNDER_WAY = [
    ("焼いている途中で一度裏返す。", [("flip", set())]),
    ("途中でアクを取る。", [("skim", set())]),
]


@pytest.mark.parametrize("sentence, expected", WHILE_UNDER_WAY)
def test_an_act_under_way_before_tochu_is_no_task(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# ラップをふんわりとする (the adverb inside the cover phrase; V row 331 forms): cover, with the adverb as its S as in
# ふんわりとラップをする (webstyle7 NOTES 16).

COVER_WITH_AN_ADVERB_INSIDE = [
    ("ラップをふんわりとしてレンジで加熱する。",
     [("cover", {"U:ラップ", "S:ふんわり"}), ("microwave", {"E:電子レンジ"})]),
    ("ふんわりとラップをしてレンジで加熱する。",
     [("cover", {"U:ラップ", "S:ふんわり"}), ("microwave", {"E:電子レンジ"})]),
]


@pytest.mark.parametrize("sentence, expected", COVER_WITH_AN_ADVERB_INSIDE)
def test_a_cover_phrase_with_an_adverb_inside_is_cover(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# Places on cookware are no cookware code: 鍋底 (the pot's bottom, E row 2 no longer lists it: webstyle5/dev n03 and
# webstyle7/dev r04 code nothing), and cookware qualifying a noun of a state clause (鍋のふちに泡が出てきたら,
# spec 3a rule 2b: the state is no task; the cookware only locates it). Negatives: cookware as a state's subject
# (フライパンが温まったら) and as a destination stay coded.

PLACES_ON_COOKWARE = [
    ("鍋底をこするように混ぜる。", [("mix", set())]),
    ("鍋のふちに小さな泡が出てきたら火を止める。", [("heat_off", set())]),
    ("フライパンが温まったら油をひく。", [("heat", {"E:フライパン"}), ("add", {"A:油"})]),
    ("鍋に水を入れる。", [("add", {"E:鍋", "A:水"})]),
]


@pytest.mark.parametrize("sentence, expected", PLACES_ON_COOKWARE)
def test_places_on_cookware_are_no_cookware_code(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# 薄皮 (the thin skin of roe or a segment) is a part of a food (vocab/phrases/food_parts.tsv): where the food is
# coded it only locates the act (明太子は薄皮に切り込みを入れる: no F:薄皮). Negative: named alone it is the food.

PARTS_THAT_LOCATE = [
    ("明太子は薄皮に切り込みを入れる。", [("cut", {"F:明太子"})]),
    ("薄皮をむく。", [("peel", {"F:薄皮"})]),
]


@pytest.mark.parametrize("sentence, expected", PARTS_THAT_LOCATE)
def test_a_thin_skin_only_locates_the_act(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# UniDic files グラス (a glass) under the lemma ガラス (glass, the material): a katakana loanword names a table row only
# as that row spells it, so ガラスの器 is the 器 (U row 皿) alone. Negatives: グラス and the listed ボール stay.

LOANWORDS = [
    ("ガラスの器に白玉を盛る。", [("transfer", {"U:皿", "F:白玉"})]),
    ("グラスにサイダーを注ぐ。", [("pour", {"U:グラス", "F:サイダー"})]),
    ("ボールに卵を割り入れる。", [("crack", {"U:ボウル", "F:卵"})]),
]


@pytest.mark.parametrize("sentence, expected", LOANWORDS)
def test_a_loanword_names_a_row_only_as_it_spells_it(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# A に after a time noun (熱いうちに, 食べる直前に) is a time, no destination: 出す (V row 703, transfer with a target)
# stays no task there (お出しする, serving at table, has no row: webstyle7 NOTES 13). Negatives: a real destination.

TIMES_ARE_NO_PLACES = [
    ("熱いうちにお出しします。", []),
    ("熱いうちに皿に出す。", [("transfer", {"U:皿"})]),
]


@pytest.mark.parametrize("sentence, expected", TIMES_ARE_NO_PLACES)
def test_a_time_before_ni_is_no_destination(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# A sheet a food is shaped in wraps it (spec section 1: ラップ that covers, wraps or lines is U): ラップでにぎる is
# U:ラップ. Negative: a sheet used as the tool of another operation stays T.

SHEETS_THAT_SHAPE = [
    ("ご飯をラップで三角ににぎる。", [("shape", {"F:ご飯", "U:ラップ"})]),
    ("アルミホイルで皮をこそげる。", [("peel", {"T:アルミ箔"})]),
]


@pytest.mark.parametrize("sentence, expected", SHEETS_THAT_SHAPE)
def test_a_sheet_food_is_shaped_in_is_u(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# The dialect adverb よう (= よく, webstyle6 NOTES 13) after で, which UniDic reads as the stem of ようだ
# (キッチンペーパーでよう拭いて): an S adverb when a verb follows it directly. Negatives: 〜ように stays a purpose.

DIALECT_YOU = [
    ("水気をキッチンペーパーでよう拭く。", [("wipe", {"T:キッチンペーパー", "S:よう"})]),
    ("焦げないように混ぜる。", [("mix", set())]),
]


@pytest.mark.parametrize("sentence, expected", DIALECT_YOU)
def test_dialect_you_before_a_verb_is_an_adverb(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected
