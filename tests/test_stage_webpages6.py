"""Patterns of real recipe pages that the session-6 blind corpus showed the analysis missing: one named pattern
per block, each backed by a vocab row, with positive and negative cases side by side.

Every sentence here was written for these tests; the corpus only showed which class to look for.
"""

from __future__ import annotations

import pytest

from tests.test_stage_tables import INGREDIENTS, reason_of, stages, tasks_of  # noqa: F401 (a fixture)

# --------------------------------------------------------------------------
# 衣 steps: くぐらせる (spec section 3 marinate) is written くぐら+せ+て / くぐら+せ+ます on most pages: V row 314
# matched through the causative auxiliary's conjugated stem (CAUSATIVE_FORMS below).

THROUGH_BATTER = [
    ("えびを衣にくぐらせて油に入れる。", [("marinate", {"F:海老", "F:衣"}), ("add", {"A:油"})]),
    ("豚肉を溶き卵にくぐらせ、パン粉をつける。", [("marinate", {"F:豚肉", "F:溶き卵"}), ("sprinkle", {"F:パン粉"})]),
    ("なすは衣にくぐらせます。", [("marinate", {"F:茄子", "F:衣"})]),
    ("えびを衣にくぐらせる。", [("marinate", {"F:海老", "F:衣"})]),  # the plain form, matched before
]


@pytest.mark.parametrize("sentence, expected", THROUGH_BATTER)
def test_kuguraseru_in_every_conjugated_form_is_marinate(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# Adverbs that pages write for the listed S words (spec 3a rule 7: 時々, 一気に): こまめに is 時々 and 一度に
# is 一気に (S rows 8 and 9); もう一度 (once more) is a sequence word, not S.

FREQUENCY_ADVERBS = [
    ("アクはこまめにすくい取る。", [("skim", {"S:時々"})]),
    ("砂糖を一度に加える。", [("add", {"A:砂糖", "S:一気に"})]),
    ("もう一度1分揚げる。", [("deep_fry", {"S:1分"})]),  # negative: no S for もう一度
]


@pytest.mark.parametrize("sentence, expected", FREQUENCY_ADVERBS)
def test_komame_ni_and_ichido_ni_are_the_listed_adverbs(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# Frying at two temperatures: 油の温度を180℃に上げる raises the heat like 火を強める (spec section 3 heat); V row
# 699 is 上げる only with 温度 as its object, so ザルにあげる stays drain and 揚げる stays deep_fry.

RAISING_THE_OIL_TEMPERATURE = [
    ("揚げ油の温度を180℃に上げて、鶏肉を1分揚げる。",
     [("heat", {"A:揚げ油", "S:180度"}), ("deep_fry", {"F:鶏肉", "S:1分"})]),
    ("フライパンの温度を少し上げる。", [("heat", {"E:フライパン"})]),
    ("じゃがいもをザルにあげる。", [("drain", {"F:じゃがいも", "U:ザル"})]),  # negatives: other senses of あげる
    ("鶏肉をカラッと揚げる。", [("deep_fry", {"F:鶏肉", "S:カラッと"})]),
]


@pytest.mark.parametrize("sentence, expected", RAISING_THE_OIL_TEMPERATURE)
def test_raising_the_oil_temperature_is_heat(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# Microwave steps on home-cook pages end on the bare noun チン (「レンジで2分チン♪」), without する (V row 260).

MICROWAVE_CHIN = [
    ("600Wのレンジで2分チン♪", [("microwave", {"E:電子レンジ", "S:2分"})]),
    ("ラップをして電子レンジで1分チンする。", [("cover", {"U:ラップ"}), ("microwave", {"E:電子レンジ", "S:1分"})]),
]


@pytest.mark.parametrize("sentence, expected", MICROWAVE_CHIN)
def test_a_bare_chin_is_microwave(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# Remarks after the instructions (spec 3a rule 8, comment): a 〜と…くなる remark in the plain form (the polite
# くなります was already a decisive ending) and a storage note ending on 食べきってください, whose 切る is no cut
# (vocab/phrases/comments.tsv). Negatives: a step that ends on a cooking verb keeps its task, and a serving line
# ending on お召し上がりください keeps its instructions.

from kitchen_planner.types import Exclusion  # noqa: E402


@pytest.mark.parametrize("sentence", [
    "ひと晩おくと、味がなじんでより深くなる。",
    "冷蔵で3日以内に食べきってください。",
    "保存容器に入れ、2日以内に食べ切ってください。",
])
def test_a_result_remark_or_storage_note_is_a_comment(stages, sentence):
    assert tasks_of(stages, sentence) == []
    assert reason_of(stages, sentence) is Exclusion.COMMENT


def test_a_step_that_ends_on_its_cooking_verb_is_kept(stages):
    assert tasks_of(stages, "玉ねぎがやわらかくなるまで煮る。") == [("simmer", set())]  # a state clause codes no food (rule 2b)
    assert tasks_of(stages, "器に盛り、温かいうちにお召し上がりください。") == [("transfer", {"U:皿"})]  # 器 is a form of the U row 皿


# --------------------------------------------------------------------------
# Baking cups (spec section 1 U: small containers): シリコンカップ, 紙カップ, グラシンカップ, アルミカップ are forms of
# U row 20 (プリンカップ, with マフィンカップ and ココット); before, シリコンカップ was read as the マグカップ inside it.

BAKING_CUPS = [
    ("生地をシリコンカップに入れる。", [("add", {"F:生地", "U:プリンカップ"})]),
    ("生地をグラシンカップに流し入れる。", [("pour", {"F:生地", "U:プリンカップ"})]),
    ("マグカップに生地を入れる。", [("add", {"U:マグカップ", "F:生地"})]),  # negative: a mug stays a mug
]


@pytest.mark.parametrize("sentence, expected", BAKING_CUPS)
def test_baking_cups_are_the_cup_row(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# Dough steps of baking pages: ひとまとめにする is まとめる (spec section 3 shape; rule 15), and まとめ直す, which
# UniDic reads as one verb (纏め直す), is the compound of まとめる (rule 4: the first verb decides); V rows 700, 701.
# The plain まとめる after another verb stays one shape of its own.

DOUGH_SHAPING = [
    ("生地をひとまとめにしてラップで包む。", [("shape", {"F:生地"}), ("wrap", {"U:ラップ"})]),
    ("残った生地はまとめ直して、めん棒でのばす。", [("shape", {"F:生地"}), ("shape", {"T:麺棒"})]),
    ("ひき肉を粘りが出るまでこねてまとめる。", [("knead", {"F:ひき肉"}), ("shape", set())]),
]


@pytest.mark.parametrize("sentence, expected", DOUGH_SHAPING)
def test_gathering_dough_is_shape(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# A recipe's own dipping sauce is F (spec section 1: a recipe's own 煮汁, たれ or 漬け汁 are F): 天つゆ is a form
# of the F row たれ (vocab/sources/F_curated.tsv), no longer an A row; めんつゆ (a bought seasoning) stays A.

def test_tentsuyu_is_a_recipes_own_sauce(stages):
    assert tasks_of(stages, "天つゆを添える。") == [("serve", {"F:たれ"})]
    assert tasks_of(stages, "鍋にめんつゆを入れる。") == [("add", {"E:鍋", "A:めんつゆ"})]


# --------------------------------------------------------------------------
# Meat preparation: (余分な) 脂／脂肪を取る on a piece of meat is trim like 筋を取る (spec section 3 trim; V row
# 144); before, the sentence gave no task at all. アクを取る stays skim.

TRIMMING_FAT = [
    ("鶏肉は余分な皮と脂を取る。", [("trim", {"F:鶏肉"})]),
    ("豚肉の余分な脂肪を取る。", [("trim", {"F:豚肉"})]),
    ("鍋のアクを取る。", [("skim", {"E:鍋"})]),
]


@pytest.mark.parametrize("sentence, expected", TRIMMING_FAT)
def test_taking_off_the_fat_of_meat_is_trim(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# Stretched adverbs of home-cook pages (軽〜く, やさし〜く; spec 3a rule 7): UniDic reads them as the adjective, so
# S rows 1 and 26 hold the stretched spellings (よ〜く was already read as the adverb よく). The adjective in
# its own sense (軽い) stays no S.

STRETCHED_ADVERBS = [
    ("卵を軽〜く混ぜる。", [("mix", {"F:卵", "S:軽く"})]),
    ("卵を軽ーく溶く。", [("mix", {"F:卵", "S:軽く"})]),
    ("卵をやさし〜く混ぜる。", [("mix", {"F:卵", "S:優しく"})]),
    ("軽い生地をボウルに入れる。", [("add", {"F:生地", "U:ボウル"})]),
]


@pytest.mark.parametrize("sentence, expected", STRETCHED_ADVERBS)
def test_stretched_adverbs_are_their_s_rows(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# Intensifiers are no S (spec 3a rule 7: the shape or size of a cut is no S, nor is the word that grades it):
# ごく grades the next word like とても (vocab/phrases/not_s_adverbs.tsv); a manner adverb stays S.

INTENSIFIERS = [
    ("キャベツはごく細いせん切りにする。", [("cut", {"F:キャベツ"})]),
    ("玉ねぎをごく薄く切る。", [("cut", {"F:玉ねぎ"})]),
    ("玉ねぎをじっくり炒める。", [("stir_fry", {"F:玉ねぎ", "S:じっくり"})]),
]


@pytest.mark.parametrize("sentence, expected", INTENSIFIERS)
def test_an_intensifier_is_no_s(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# 打ち粉用の薄力粉, 揚げ油用のサラダ油: X用の Y names what Y is for; Y is the food acted on and X is no code
# (vocab/phrases/not_objects.tsv, purpose; spec section 2). 打ち粉 as the object itself stays coded.

PURPOSE_MODIFIERS = [
    ("えびに打ち粉用の薄力粉を薄くまぶす。", [("sprinkle", {"F:海老", "F:薄力粉", "S:薄く"})]),
    ("鍋に揚げ油用のサラダ油を入れる。", [("add", {"E:鍋", "A:サラダ油"})]),
    ("打ち粉をまぶす。", [("sprinkle", {"F:打ち粉"})]),
]


@pytest.mark.parametrize("sentence, expected", PURPOSE_MODIFIERS)
def test_the_food_a_thing_is_for_is_no_code(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# Causative verbs in their conjugated forms: UniDic splits なじませて into なじま|せ|て, and the auxiliary せる /
# させる / れる / られる (any conjugation: せ, させ, れ, られ) ends the verb form a V row spells, like its plain
# form does. Any other auxiliary still ends no code (a match never ends on ない or ます).

CAUSATIVE_FORMS = [
    ("豚肉を10分なじませて焼く。", [("rest", {"F:豚肉", "S:10分"}), ("bake", set())]),
    ("キャベツに塩をなじませます。", [("rest", {"F:キャベツ", "A:塩"})]),
    ("キャベツに塩をなじませ、水気を絞る。", [("rest", {"F:キャベツ", "A:塩"}), ("drain", set())]),
    ("キャベツに塩をなじませる。", [("rest", {"F:キャベツ", "A:塩"})]),  # the plain form, matched before
    ("豚肉を衣に潜らせて揚げる。", [("marinate", {"F:豚肉", "F:衣"}), ("deep_fry", set())]),  # kanji spelling
    ("牛乳を沸騰させます。", [("boil", {"F:牛乳"})]),
]


@pytest.mark.parametrize("sentence, expected", CAUSATIVE_FORMS)
def test_a_causative_verb_in_any_conjugation_is_its_v_row(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


@pytest.mark.parametrize("text, ends_on_verb_form", [
    ("なじませて", True), ("混ぜられて", True), ("しんなりさせて", True), ("くぐらせます", True),
    ("混ぜない", False), ("混ぜます", False), ("酢です", False),
])
def test_only_the_causative_and_passive_auxiliaries_end_a_code(text, ends_on_verb_form):
    from kitchen_planner.analysis.extraction import _content_span
    from kitchen_planner.analysis.morphology import tokenize
    morphemes = tokenize(text)
    # the span from the first token to the first auxiliary (せ of なじま|せ|て, ない of 混ぜ|ない)
    last = min(i for i, m in enumerate(morphemes) if m.pos1 == "助動詞")
    assert _content_span(morphemes, 0, last + 1) is ends_on_verb_form


# --------------------------------------------------------------------------
# A verb token names no thing: 出し of 冷蔵庫から出して is the verb 出す (UniDic 動詞), though the だし row (A 450)
# spells a form 出し; the noun 出し (鍋に出しを入れる) and 出し汁 keep their A code. The rows of things (A, F, E,
# U, T) are left out for a one-token verb span, in extraction before any rule looks at them.

VERB_SPELLED_LIKE_A_FOOD = [
    ("豚肉を冷蔵庫から出して切る。", [("F", "豚肉"), ("E", "冷蔵庫")]),
    ("豚肉を袋から出します。", [("F", "豚肉")]),
    ("鍋に出しを入れる。", [("E", "鍋"), ("A", "だし")]),  # negatives: the noun, alone and in a compound
    ("出し汁で煮る。", [("A", "だし")]),
]


@pytest.mark.parametrize("sentence, expected", VERB_SPELLED_LIKE_A_FOOD)
def test_a_verb_token_matches_no_thing_row(stages, sentence, expected):
    from tests.test_stage_tables import codes_of
    from kitchen_planner.types import CodeType
    assert codes_of(stages, sentence, CodeType.A, CodeType.F, CodeType.E, CodeType.U, CodeType.T) == expected


# --------------------------------------------------------------------------
# 「〜ればOK」「〜ればよい」「〜たらOK」: "doing this is enough" instructs the clause before it; its verbs are tasks
# (vocab/phrases/comments.tsv, sufficient). Negatives: 〜てもOK (permission), 〜とよい (advice, rule 8), a state
# clause before OK (通ればOK) and しなくてOK stay comments.

ENOUGH_ENDINGS = [
    ("じゃがいもを弱火で8分煮ればOK！", [("simmer", {"F:じゃがいも", "C:low", "S:8分"})]),
    ("蓋をして3分蒸らせばOKです♪", [("cover", set()), ("rest", {"S:3分"})]),
    ("最後に塩を振ればよい。", [("sprinkle", {"A:塩"})]),
    ("バターを加えて混ぜればいいです。", [("add", {"A:バター"}), ("mix", set())]),
    ("玉ねぎを炒めたらOK", [("stir_fry", {"F:玉ねぎ"})]),
]


@pytest.mark.parametrize("sentence, expected", ENOUGH_ENDINGS)
def test_an_instruction_said_to_be_enough_gives_its_tasks(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


@pytest.mark.parametrize("sentence", ["チーズをのせてもOK。", "仕上げに塩を振るとよい。", "竹串がすっと通ればOK。",
                                      "皮はむかなくてOKです。"])
def test_permission_advice_and_a_state_before_ok_stay_comments(stages, sentence):
    assert tasks_of(stages, sentence) == []
    assert reason_of(stages, sentence) is Exclusion.COMMENT



# --------------------------------------------------------------------------
# ふつふつしてきたら, ぐつぐつしてきたら: a sound word of bubbling with する is 煮立ったら (spec 3a rules 3 and 15: boil;
# vocab/phrases/intransitive_verbs.tsv since session 8, where webstyle6/dev c07, m06 and webstyle7/dev h07 read it
# so and webstyle/dev a10 as a state), its sound word no S (rule 11), and the main clause keeps its tasks.
# 煮立ったら, with or without ふつふつと, is the operation's temporal clause (rule 3): boil.

SOUND_STATES = [
    ("ふつふつしてきたら豚肉を入れる。", [("boil", set()), ("add", {"F:豚肉"})]),
    ("ぐつぐつしてきたら弱火にして、チーズを加える！！", [("boil", set()), ("heat", {"C:low"}), ("add", {"F:チーズ"})]),
    ("牛乳を温め、ふつふつしてきたら火を止める。", [("heat", {"F:牛乳"}), ("boil", set()), ("heat_off", set())]),
    ("ふつふつと煮立ったらバターを加える。", [("boil", {"S:ふつふつ"}), ("add", {"A:バター"})]),
]


@pytest.mark.parametrize("sentence, expected", SOUND_STATES)
def test_a_bubbling_state_clause_keeps_the_main_clause_task(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# …完成☆混ぜすぎ注意！！: a decisive remark (〜注意) after a casual break mark (☆, ♪, ★, an emoji;
# vocab/phrases/sentence_breaks.tsv) is a remark alone; the instructions before the mark keep their tasks. The
# sentence stays one (spec 3a rule 1). Negatives: the remark alone, or after 、, is still a comment; a group mark
# (鍋に☆の…) is no break.

REMARK_AFTER_A_BREAK = [
    ("キャベツを加えてさっと炒めたら完成☆炒めすぎ注意！！", [("add", {"F:キャベツ"}), ("stir_fry", {"S:さっと"})]),
    ("チーズをのせて2分焼く♪焦げ付きに注意", [("transfer", {"F:チーズ"}), ("bake", {"S:2分"})]),
    ("バターを溶かす★焦がしすぎ注意！", [("dissolve", {"A:バター"})]),
    ("玉ねぎを弱火で炒める\U0001F373焦げ付きに注意", [("stir_fry", {"F:玉ねぎ", "C:low"})]),
]


@pytest.mark.parametrize("sentence, expected", REMARK_AFTER_A_BREAK)
def test_a_remark_after_a_casual_break_leaves_the_instruction(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


@pytest.mark.parametrize("sentence", ["混ぜすぎ注意！！", "焦げ付きに注意♪", "玉ねぎを炒めるときは、焦げ付きに注意。"])
def test_a_remark_with_no_break_before_it_stays_a_comment(stages, sentence):
    assert tasks_of(stages, sentence) == []
    assert reason_of(stages, sentence) is Exclusion.COMMENT


def test_a_group_mark_is_no_break(stages):
    # ☆ before の names a group: were it a break, the add before it would stay a task
    assert tasks_of(stages, "鍋に油を入れて☆の調味料を加え、焦がさないように注意。") == []


# --------------------------------------------------------------------------
# A food named with a step reference is that step's intermediate product (spec 3a rule 10): F:@3|だし汁 even
# where the word alone is an A (だし汁). Negative: without the reference だし汁 stays A.

REFERENCED_SEASONINGS = [
    ("3のだし汁を鍋に注ぐ。", [("pour", {"F:だし@3", "E:鍋"})]),
    ("2の牛乳とだしを加える。", [("add", {"F:牛乳@2", "F:だし@2"})]),
    ("だし汁を鍋に注ぐ。", [("pour", {"A:だし", "E:鍋"})]),
]


@pytest.mark.parametrize("sentence, expected", REFERENCED_SEASONINGS)
def test_a_referenced_food_is_an_intermediate_product(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# Noodles boiled "N minutes shorter/longer than the packet says" (表示時間より1分短く): the number after より is a
# difference from another time, not the operation's duration (spec 3a rule 7; quantity_prefixes row より).
# Negative: a plain duration stays S.

PACKET_TIME_DIFFERENCES = [
    ("うどんは袋の表示時間より30秒短くゆでる。", [("parboil", {"F:うどん"})]),
    ("そばを表示より1分長めにゆでる。", [("parboil", {"F:そば"})]),
    ("うどんを3分ゆでる。", [("parboil", {"F:うどん", "S:3分"})]),
]


@pytest.mark.parametrize("sentence, expected", PACKET_TIME_DIFFERENCES)
def test_a_difference_from_the_packet_time_is_no_duration(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# Wetting the hands or a tool (手に水をつける) is no operation (spec 3a rule 15; object_senses row 水/付ける):
# nothing is soaked. Negative: soaking a food in water (水につける: the water is the target) stays marinate.

WETTING_HANDS = [
    ("手に水をつけてご飯を丸める。", [("shape", {"F:ご飯"})]),
    ("スプーンに水をつけて生地をすくう。", [("transfer", {"T:スプーン", "F:生地"})]),
    ("わかめは水につけて戻す。", [("marinate", {"F:わかめ", "A:水"})]),
]


@pytest.mark.parametrize("sentence, expected", WETTING_HANDS)
def test_wetting_the_hands_is_no_marinate(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# 出す as taking out (spec 3a rule 15, as 取り出す: transfer), V rows 702/703: only with a から phrase (冷蔵庫から
# 出す) or a destination (器に出す, turning out a pudding); the place it comes from is coded. Negative: 香りを出す
# (bringing out a flavour) has neither and gives no task.

TAKING_OUT = [
    ("バターは冷蔵庫から出しておく。", [("transfer", {"A:バター", "E:冷蔵庫"})]),
    ("ケーキを型から出して網にのせる。", [("transfer", {"F:ケーキ", "U:型"}), ("transfer", {"U:網"})]),
    ("プリンを器に出す。", [("transfer", {"F:プリン", "U:皿"})]),  # 器 is a form of the U row 皿
    ("香りを出す。", []),
]


@pytest.mark.parametrize("sentence, expected", TAKING_OUT)
def test_dasu_from_or_onto_a_place_is_transfer(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# Pouring off the cooking liquid: 煮汁/ゆで汁を切る is drain like 湯を切る (V row 388 objects), and what is
# poured off is not coded (spec 3a rule 6; removed row 煮汁). Negative: 煮汁を回しかける uses it: F:煮汁.

POURING_OFF_THE_LIQUID = [
    ("ゆで汁をきる。", [("drain", set())]),
    ("豆が煮えたら煮汁をきる。", [("simmer", {"F:豆"}), ("drain", set())]),
    ("煮汁を回しかける。", [("pour", {"F:煮汁"})]),
]


@pytest.mark.parametrize("sentence, expected", POURING_OFF_THE_LIQUID)
def test_cutting_the_cooking_liquid_is_drain(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# Casual writers double a verb's stem (もみもみ, こねこね, まぜまぜ): the verb itself (spec 3a rule 15; variants of
# V rows 570, 572, 60), with or without する; UniDic tags the doubled stem as an adverb, which was an S code.

DOUBLED_STEMS = [
    ("袋の上からもみもみする。", [("knead", set())]),
    ("ひき肉をこねこねして丸める。", [("knead", {"F:ひき肉"}), ("shape", set())]),
    ("たれをまぜまぜ。", [("mix", {"F:たれ"})]),
]


@pytest.mark.parametrize("sentence, expected", DOUBLED_STEMS)
def test_a_doubled_verb_stem_is_the_verb(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# Frying in two stages: 180℃に上げる (raise the oil to a temperature, no 温度 object) is heat (V row 704:
# after an S code that is no duration and its に); 揚げる written in kana with a duration (2分あげる) is
# deep_fry (V row 705). Negatives: ザルにあげる stays drain; a bare あげる is no task.

TWO_STAGE_FRYING = [
    ("油を180℃に上げ、2分揚げる。", [("heat", {"A:油", "S:180度"}), ("deep_fry", {"S:2分"})]),
    ("最後に180℃に上げる。", [("heat", {"S:180度"})]),
    ("さらに2分あげる。", [("deep_fry", {"S:2分"})]),
    ("ザルにあげて10分おく。", [("drain", {"U:ザル"}), ("rest", {"S:10分"})]),
    ("手をあげる。", []),
]


@pytest.mark.parametrize("sentence, expected", TWO_STAGE_FRYING)
def test_raising_to_a_temperature_and_kana_ageru(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# Boiling off what is not wanted: 酸味を飛ばす is boil like アルコールを飛ばす (spec section 3; V row 174
# objects). Negative: a 飛ばす with another object (粉を飛ばす, blowing off flour; 水気を飛ばす, drying on the heat:
# session 9, webstyle9 NOTES 12 and tests/test_stage_webpages9.py) gives no task.

BOILING_OFF = [
    ("1分ほど煮詰めて酸味を飛ばす。", [("simmer", {"S:1分"}), ("boil", set())]),
    ("強火で水気を飛ばす。", []),
    ("粉を飛ばす。", []),
]


@pytest.mark.parametrize("sentence, expected", BOILING_OFF)
def test_boiling_off_sourness_or_moisture_is_boil(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# 絡む, the intransitive of 絡める (mix), in a temporal clause is a mix task coding its subject (spec 3a rule 14;
# intransitive_verbs row). Negative: in an until-clause (絡むまで炒める) it is the end of the main operation.

COATED_WITH_SAUCE = [
    ("全体にたれが絡んだら火を止める。", [("mix", {"F:たれ"}), ("heat_off", set())]),
    ("たれが絡むまで炒める。", [("stir_fry", set())]),
]


@pytest.mark.parametrize("sentence, expected", COATED_WITH_SAUCE)
def test_a_sauce_that_has_coated_is_mix(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# A group mark with の and the names of some of its members (Aの砂糖と水, 【A】の熱湯) names those members only, not
# the whole group (spec section 2). Negatives: the mark alone and the mark with a tail (Aの調味料) are every
# member; a member whose name runs on into a longer listed word (水 of 水溶き片栗粉) is that word.

from kitchen_planner.analysis.pipeline import analyze_text  # noqa: E402

NAMED_GROUP = ("【A】", "砂糖 大さじ2", "水 大さじ1", "熱湯 大さじ1", "【B】", "卵 2個", "卵黄 1個", "牛乳 100ml",
               "水溶き片栗粉 適量")

NAMED_MEMBERS = [
    ("鍋にAの砂糖と水を入れる。", [("add", ["E:鍋", "A:砂糖", "A:水"])]),
    ("【A】の熱湯を注ぐ。", [("pour", ["A:熱湯"])]),
    ("Bの卵と卵黄をボウルに入れ、Bの牛乳を加える。", [("add", ["F:卵", "F:卵黄", "U:ボウル"]), ("add", ["F:牛乳"])]),
    ("Bの水溶き片栗粉を加える。", [("add", ["F:水溶き片栗粉"])]),
    ("Aを加える。", [("add", ["A:砂糖", "A:水", "A:熱湯"])]),
    ("Aの調味料を加える。", [("add", ["A:砂糖", "A:水", "A:熱湯"])]),
]


@pytest.mark.parametrize("sentence, expected", NAMED_MEMBERS)
def test_a_group_mark_naming_members_is_those_members(sentence, expected):
    text = "テスト\n[ingredients]\n" + "\n".join(NAMED_GROUP) + "\n[steps]\n1. " + sentence + "\n"
    tasks = analyze_text(text).steps[0].tasks
    assert [(t.operation, [f"{c.type.value}:{c.word}" for c in t.codes]) for t in tasks] == expected


# --------------------------------------------------------------------------
# A range of step references (1〜3を, 手順2～4を) is each step of the range as written (spec 3a rule 10:
# F:@1, F:@2, F:@3). Negatives: a range with a unit is a duration; a range past the recipe's steps (5 here)
# is no reference.

STEP_RANGES = [
    ("1〜3を鍋に入れる。", [("add", {"F:@1", "F:@2", "F:@3", "E:鍋"})]),
    ("手順2～4を混ぜる。", [("mix", {"F:@2", "F:@3", "F:@4"})]),
    ("2〜3分煮る。", [("simmer", {"S:2〜3分"})]),
    ("1〜9を混ぜる。", [("mix", set())]),
]


@pytest.mark.parametrize("sentence, expected", STEP_RANGES)
def test_a_range_of_step_references_is_each_step(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# Dialect writers use the ウ音便 of an adverbial adjective (薄う, 軽う, 手早う for 薄く, 軽く, 手早く): the S row's
# variants (spec 3a rule 7; S rows 1, 12, 15, 17, 24, 25, 26, 44), coded as the standard word.

DIALECT_ADVERBS = [
    ("鶏肉に小麦粉を薄うまぶす。", [("sprinkle", {"F:鶏肉", "F:小麦粉", "S:薄く"})]),
    ("フライパンで軽う炒める。", [("stir_fry", {"E:フライパン", "S:軽く"})]),
    ("卵を手早う混ぜる。", [("mix", {"F:卵", "S:手早く"})]),
]


@pytest.mark.parametrize("sentence, expected", DIALECT_ADVERBS)
def test_a_dialect_adverb_is_its_s_row(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# Restatement across sentences (spec 3a rule 13) drops a sentence's first task only when that clause itself is
# temporal (煮えたら器に盛る after 煮る): an instruction whose own temporal clause restates it (ししとうも焼いて、
# 焼けたら) is a task of its own even after another bake. Negatives: the cross-sentence restatement stays.

def _recipe_tasks(ingredients, sentence):
    text = "テスト\n[ingredients]\n" + "\n".join(ingredients) + "\n[steps]\n1. " + sentence + "\n"
    return [(t.operation, [f"{c.type.value}:{c.word}" for c in t.codes]) for t in analyze_text(text).steps[0].tasks]


RESTATED_INSTRUCTIONS = [
    ("鮭を入れて焼く。しいたけも一緒に焼いて、焼けたら取り出す。",
     [("add", ["F:鮭"]), ("bake", []), ("bake", ["F:しいたけ"]), ("transfer", [])]),
    ("鍋で煮る。煮えたら器に盛る。", [("simmer", ["E:鍋"]), ("transfer", ["U:皿"])]),
]


@pytest.mark.parametrize("sentence, expected", RESTATED_INSTRUCTIONS)
def test_an_instruction_restated_by_its_own_clause_stays_a_task(sentence, expected):
    assert _recipe_tasks(("鮭 2切れ", "しいたけ 4枚"), sentence) == expected


# --------------------------------------------------------------------------
# A mould (型) is typed by use (spec section 1, like sheets; sheets.tsv row 型, kind mould): U where it holds what
# is poured or baked in it, T where it is the cutter (で) of a cut (型で抜く). Negatives: 型に流し入れる, 型から出す.

MOULD_OR_CUTTER = [
    ("好みの型で抜き、天板に並べる。", [("cut", {"T:型"}), ("transfer", {"U:天板"})]),
    ("生地を型に流し入れる。", [("pour", {"F:生地", "U:型"})]),
    ("型から出す。", [("transfer", {"U:型"})]),
]


@pytest.mark.parametrize("sentence, expected", MOULD_OR_CUTTER)
def test_a_mould_is_a_tool_only_as_a_cutter(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# A relative clause whose head is a food named with a step reference (水気を切った2の豚肉): the head is coded on the
# relative clause's task too (spec 3a rules 10 and 12); the reference's の no longer stands between them.
# Negatives: the reference alone, a list after it, and a container named with it are as before.

REFERENCED_RELATIVE_HEADS = [
    ("水気を切った2の豚肉を加える。", [("drain", {"F:豚肉@2"}), ("add", {"F:豚肉@2"})]),
    ("2の豚肉を加える。", [("add", {"F:豚肉@2"})]),
    ("2のキャベツ、玉ねぎを炒める。", [("stir_fry", {"F:キャベツ@2", "F:玉ねぎ@2"})]),
    ("1のボウルに卵を入れる。", [("add", {"U:ボウル", "F:@1", "F:卵"})]),
]


@pytest.mark.parametrize("sentence, expected", REFERENCED_RELATIVE_HEADS)
def test_a_referenced_food_heads_its_relative_clause(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# Sweets and vegetable prep as pages word them: ヘタ/芯を落とす is trim like ヘタを取る (spec section 3 trim; V row 706,
# only with those objects); 型から外す (out of the mould) is transfer like 取り出す (V row 707, only with a から
# phrase); 八分立て/七分立てにする (whipping cream to a stage) is whisk (V row 708). Negatives: 余分な粉を落とす is no
# task, 卵を鍋に落とす stays add, 種を外す stays trim.

SWEETS_AND_PREP_WORDING = [
    ("なすはヘタを落として縦半分に切る。", [("trim", {"F:茄子"}), ("cut", set())]),
    ("余分な粉を落とす。", []),
    ("卵を鍋に落とす。", [("add", {"F:卵", "E:鍋"})]),
    ("粗熱が取れたら型から外す。", [("rest", set()), ("transfer", {"U:型"})]),
    ("ピーマンは種を外す。", [("trim", {"F:ピーマン"})]),
    ("生クリームを八分立てにする。", [("whisk", {"F:生クリーム"})]),
    ("生クリームを七分立てに泡立てる。", [("whisk", {"F:生クリーム"})]),
]


@pytest.mark.parametrize("sentence, expected", SWEETS_AND_PREP_WORDING)
def test_sweets_and_prep_wording_gives_the_listed_operation(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# Coating (衣/パン粉をつける, V row 697, sprinkle) is tried before soaking in a liquid (V row 316, marinate, which
# needs a に phrase and a liquid in the clause): 「…の順に衣をつける」 names both, and coats. Negative: えびを溶き卵に
# つける (the food dipped in the liquid) stays marinate.

COATING_BEFORE_SOAKING = [
    ("小麦粉、溶き卵、パン粉の順に衣をつける。", [("sprinkle", {"F:小麦粉", "F:溶き卵", "F:パン粉", "F:衣"})]),
    ("えびを溶き卵につける。", [("marinate", {"F:海老", "F:溶き卵"})]),
]


@pytest.mark.parametrize("sentence, expected", COATING_BEFORE_SOAKING)
def test_a_coating_is_sprinkle_even_with_a_liquid_named(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# One table of the characters that make a mark beside them a group mark (vocab/phrases/group_mark_neighbours.tsv),
# read both where a note mark may open a sentence (※…) and where a casual mark may break one (…焼く♪…): ☆・★を,
# ☆、★を and ☆へ name the groups at the start of a sentence too. Negative: ※ before a word is a note mark.

MARKED_GROUPS = ("☆砂糖 大さじ1", "☆しょうゆ 大さじ1", "★酢 大さじ1", "卵 1個")

GROUP_MARK_NEIGHBOURS = [
    ("☆・★を混ぜる。", [("mix", ["A:砂糖", "A:しょうゆ", "A:酢"])]),
    ("☆、★を順に加える。", [("add", ["A:砂糖", "A:しょうゆ", "A:酢"])]),
    ("☆へ卵を入れる。", [("add", ["A:砂糖", "A:しょうゆ", "F:卵"])]),
    ("※焦がさないように注意。", []),
]


@pytest.mark.parametrize("sentence, expected", GROUP_MARK_NEIGHBOURS)
def test_a_mark_beside_a_particle_or_list_mark_is_a_group(sentence, expected):
    assert _recipe_tasks(MARKED_GROUPS, sentence) == expected


def test_a_part_and_its_region_noun_is_the_part(stages):
    # 茎の部分 / 軸のところ still name the part (food_parts.tsv, region); 茎の皮: the part qualifies 皮
    assert tasks_of(stages, "茎の部分は薄切りにする。") == [("cut", {"F:茎"})]
    assert tasks_of(stages, "軸のところは手で割く。") == [("cut", {"F:軸"})]
    assert tasks_of(stages, "茎の皮をむく。") == [("peel", set())]


# --------------------------------------------------------------------------
# Casual writers' verbs of putting in and pouring over (spec 3a rule 15): 放り込む/放り入れる/ぶち込む are add (V row
# 710), ぶっかける (the intensifier ぶっ + かける) is pour (V row 711). Negative: 時間をかける keeps its other sense.

CASUAL_ADD_AND_POUR = [
    ("鍋に豚肉をぶち込む。", [("add", {"E:鍋", "F:豚肉"})]),
    ("キャベツを鍋に放り込む。", [("add", {"F:キャベツ", "E:鍋"})]),
    ("キャベツを鍋に放り入れる。", [("add", {"F:キャベツ", "E:鍋"})]),
    ("たれをぶっかけて食べる。", [("pour", {"F:たれ"})]),
    ("時間をかけて炒める。", [("stir_fry", set())]),
]


@pytest.mark.parametrize("sentence, expected", CASUAL_ADD_AND_POUR)
def test_casual_verbs_of_adding_and_pouring(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# Measures against another food (湯の1%の塩, 米の1.2倍の水): the food before の, a number and の is the basis of the
# measure, not a thing acted on (spec section 1: quantities give no code; extraction._drop_measure_bases).
# Negatives: a share of the food itself (豚肉の半量を, 豚肉の1/3を) is the object.

MEASURE_BASES = [
    ("湯の1%の塩を入れる。", [("add", {"A:塩"})]),
    ("ご飯の2倍の水を入れる。", [("add", {"A:水"})]),
    ("鍋に湯を沸かし、湯の1%の塩を入れる。", [("boil", {"E:鍋", "A:湯"}), ("add", {"A:塩"})]),
    ("豚肉の半量を入れる。", [("add", {"F:豚肉"})]),
    ("豚肉の1/3を入れる。", [("add", {"F:豚肉"})]),
]


@pytest.mark.parametrize("sentence, expected", MEASURE_BASES)
def test_the_basis_of_a_measure_is_no_object(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# A size adjective before a container (小さい器, 小さな器) is no code (spec 3a rule 7 sizes): the container's own row
# (器, a form of 皿), not the small-bowl row (小さい器/小さな器 removed from U row 小鉢's variants). Negative: 小皿 is
# a word of that row.

SIZED_CONTAINERS = [
    ("小さな器に盛る。", [("transfer", {"U:皿"})]),
    ("小皿に取り分ける。", [("transfer", {"U:小鉢"})]),
]


@pytest.mark.parametrize("sentence, expected", SIZED_CONTAINERS)
def test_a_size_adjective_leaves_the_container_row(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# A thing that only measures a level (型の高さの半分まで, 器の深さの半分まで) is not coded (spec section 2; not_objects
# rows 高さ/深さ, meaning measure, matched after the thing's の). Negatives: 鍋の半分まで names the pot the water goes
# in, and 型に流す the mould poured into.

LEVEL_MEASURES = [
    ("バットにぬるま湯を型の高さの半分まで注ぐ。", [("pour", {"U:バット", "A:ぬるま湯"})]),
    ("鍋に湯を器の深さの半分まで張る。", [("add", {"E:鍋", "A:湯"})]),
    ("鍋の半分まで水を入れる。", [("add", {"E:鍋", "A:水"})]),
    ("型に生地を流す。", [("pour", {"U:型", "F:生地"})]),
]


@pytest.mark.parametrize("sentence, expected", LEVEL_MEASURES)
def test_a_thing_that_measures_a_level_is_no_code(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# An intransitive compound of a listed verb (焼き上がる, 煮上がる: intransitive_verbs rows) is not the first verb's
# transitive act (rule 4 compounds): a task in its temporal clause (rule 14), and in a relative clause none right
# after its operation (焼いて、焼き上がったものから漬ける restates the bake, rule 13; since session 8 the relative
# clause is a task elsewhere, tests/test_stage_webpages7.py). Negatives: the temporal clauses stay tasks.

INTRANSITIVE_COMPOUNDS = [
    ("鮭を焼き、焼き上がったものから漬け汁に漬ける。", [("bake", ["F:鮭"]), ("marinate", ["F:漬け汁"])]),
    ("焼き上がったら網にのせる。", [("bake", []), ("transfer", ["U:網"])]),
    ("蒸し上がったら取り出す。", [("steam", []), ("transfer", [])]),
]


@pytest.mark.parametrize("sentence, expected", INTRANSITIVE_COMPOUNDS)
def test_an_intransitive_compound_is_a_task_only_when_temporal(sentence, expected):
    assert _recipe_tasks(("鮭 2切れ",), sentence) == expected


# --------------------------------------------------------------------------
# An S adverb directly before する (色を均一にする, 軽くする) is what する makes of the thing, not the manner of another
# operation (spec 3a rule 7): no S code, even carried to the next task. Negatives: 均一に混ぜる and しっかりと切る keep
# their S.

ADVERB_BEFORE_SURU = [
    ("鍋を回して色を均一にし、火を止める。", [("heat_off", {"E:鍋"})]),
    ("均一に混ぜる。", [("mix", {"S:均一に"})]),
    ("しっかりと水気を切る。", [("drain", {"S:しっかり"})]),
]


@pytest.mark.parametrize("sentence, expected", ADVERB_BEFORE_SURU)
def test_an_adverb_made_by_suru_is_no_s(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected
