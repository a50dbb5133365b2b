"""Patterns of real recipe pages that the session-8 blind corpus (webstyle8: a camp cook, a translated foreign-cuisine
site, a baby-food / elder-care dietitian site, SNS posts; opened for development in session 8) showed the analysis
missing: one named pattern per block, each backed by a vocab row or a small rule, with positive and negative cases
side by side (docs/analysis-errors-webstyle8.md gives the error classes and their counts).

Every sentence here was written for these tests; the corpus only showed which class of writing to look for.
"""

from __future__ import annotations

import json

import pytest

from kitchen_planner.analysis.pipeline import analyze_text
from kitchen_planner.analysis.reader import read_recipe
from tests.test_stage_tables import reason_of, stages, tasks_of  # noqa: F401 (a fixture)

# --------------------------------------------------------------------------
# Casual writing drops the particle を: ふたして, フタ取って, ラップして are 蓋をする / 蓋を取る / ラップをする (cover;
# V rows 718, 719). A lid put on (ふたをのせる) or over (ふたをかぶせる) is cover too (V rows 720, 336), while
# のせる with a food stays transfer.

PARTICLE_DROPPED_COVER = [
    ("鍋にじゃがいもを入れ、ふたして弱火で煮る。", [("add", {"E:鍋", "F:じゃがいも"}), ("cover", set()),
                                                    ("simmer", {"C:low"})]),
    ("フタ取ってよく混ぜる。", [("cover", set()), ("mix", {"S:よく"})]),
    ("ラップして冷やす。", [("cover", {"U:ラップ"}), ("rest", set())]),
    ("鍋にふたをのせて煮る。", [("cover", {"E:鍋"}), ("simmer", set())]),
    ("皿にふたをかぶせる。", [("cover", {"U:皿"})]),
    ("キャベツを皿にのせる。", [("transfer", {"U:皿", "F:キャベツ"})]),
]


@pytest.mark.parametrize("sentence, expected", PARTICLE_DROPPED_COVER)
def test_cover_without_its_particle_and_lids_put_on(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# Colloquial and noun forms of listed operations (spec 3a rule 15): のっける is のせる (transfer; V row 721);
# 放置(する) with a duration is 置く for a time (rest; V row 722); without a duration it gives no task.

COLLOQUIAL_FORMS = [
    ("ご飯にチーズをのっけて焼く。", [("transfer", {"F:ご飯", "F:チーズ"}), ("bake", set())]),
    ("火を止めて10分放置する。", [("heat_off", set()), ("rest", {"S:10分"})]),
    ("火を止めて、そのまま5分放置。", [("heat_off", set()), ("rest", {"S:5分"})]),
]


@pytest.mark.parametrize("sentence, expected", COLLOQUIAL_FORMS)
def test_colloquial_forms_of_listed_operations(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# A potential form measuring softness (指でつぶせるくらい, 潰せるほど) is a state, not the operation crush: UniDic
# gives つぶせる the lemma 潰す (intransitive_forms rows つぶせ, 潰せ). The plain verb つぶす stays crush.

POTENTIAL_DEGREE = [
    ("鍋ににんじんと水を入れ、指でつぶせるくらいまでゆでる。", [("add", {"E:鍋", "F:にんじん", "A:水"}),
                                                            ("parboil", set())]),
    ("じゃがいもをフォークでつぶす。", [("crush", {"F:じゃがいも", "T:フォーク"})]),
]


@pytest.mark.parametrize("sentence, expected", POTENTIAL_DEGREE)
def test_a_potential_form_of_degree_is_no_task(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# Cookware of camp and care kitchens, typed per spec section 1: a mortar (すり鉢, moved from E) and a sieve food is
# pressed through (裏ごし器, was a variant of T 茶こし) are small cookware, U like ボウル and ザル; a cooler box is a
# container, U; a fire-pit stand, camp stoves and a mess tin stay on the heat, E.

CAMP_AND_CARE_COOKWARE = [
    ("すり鉢でじゃがいもをつぶす。", [("crush", {"U:すり鉢", "F:じゃがいも"})]),
    ("にんじんを裏ごし器でこす。", [("drain", {"F:にんじん", "U:裏ごし器"})]),
    ("卵をクーラーボックスに入れる。", [("add", {"U:クーラーボックス", "F:卵"})]),
    ("焚き火台にスキレットを置く。", [("transfer", {"E:焚き火台", "E:スキレット"})]),
    ("メスティンに水を入れる。", [("add", {"E:メスティン", "A:水"})]),
    ("カセットコンロに鍋をのせる。", [("transfer", {"E:シングルバーナー", "E:鍋"})]),
]


@pytest.mark.parametrize("sentence, expected", CAMP_AND_CARE_COOKWARE)
def test_camp_and_care_cookware_types(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# Onomatopoeic manner adverbs (spec 3a rule 7, as コトコト): ガッと / ガーッと (S row 121).

def test_an_onomatopoeic_manner_adverb_is_s(stages):
    assert tasks_of(stages, "玉ねぎを強火でガーッと炒める。") == [("stir_fry", {"F:玉ねぎ", "C:high", "S:ガッと"})]  # the headword


# --------------------------------------------------------------------------
# JSON-LD: a HowToStep with no text whose itemListElement holds HowToDirection and HowToTip parts is ONE step, its
# parts' texts in order (schema.org HowToStep); a HowToSection's HowToSteps stay steps of their own.

def test_howto_step_parts_are_one_step(tmp_path):
    document = {"@context": "https://schema.org", "@type": "Recipe", "name": "かぼちゃ煮",
                "recipeIngredient": ["かぼちゃ 200g", "水 200ml"],
                "recipeInstructions": [
                    {"@type": "HowToStep", "itemListElement": [
                        {"@type": "HowToDirection", "text": "かぼちゃを一口大に切る。"},
                        {"@type": "HowToTip", "text": "皮は残してもよい。"}]},
                    {"@type": "HowToSection", "name": "煮る", "itemListElement": [
                        {"@type": "HowToStep", "text": "鍋に水とかぼちゃを入れる。"},
                        {"@type": "HowToStep", "text": "弱火で10分煮る。"}]}]}
    path = tmp_path / "kabocha.json"
    path.write_text(json.dumps(document, ensure_ascii=False), encoding="utf-8")
    steps = read_recipe(path).steps
    assert [s.text for s in steps] == ["かぼちゃを一口大に切る。\n皮は残してもよい。", "鍋に水とかぼちゃを入れる。",
                                       "弱火で10分煮る。"]


# --------------------------------------------------------------------------
# Heat in other words: 弱い火 / 強い火 are 弱火 / 強火 (C rows 0, 2); 〜火に落とす lowers the heat (heat; V row 723,
# directly after a C code) while 落とす into a pan stays add (row 5); 粗熱取る with を dropped is rest (row 294).

HEAT_IN_OTHER_WORDS = [
    ("鍋に油を入れて、弱い火にかける。", [("add", {"E:鍋", "A:油"}), ("heat", {"C:low"})]),
    ("強い火で一気に炒める。", [("stir_fry", {"C:high", "S:一気に"})]),
    ("沸いたら中火に落として5分煮る。", [("boil", set()), ("heat", {"C:medium"}), ("simmer", {"S:5分"})]),
    ("鍋にバターを落とす。", [("add", {"A:バター", "E:鍋"})]),
    ("取り出して粗熱取ったら切る。", [("transfer", set()), ("rest", set()), ("cut", set())]),
]


@pytest.mark.parametrize("sentence, expected", HEAT_IN_OTHER_WORDS)
def test_heat_in_other_words(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# A counted noun form of a listed operation, as ひと混ぜする (row 73): ひと巻きする is 巻く (wrap; V row 724).

@pytest.mark.parametrize("sentence, expected", [
    ("手前からひと巻きしてください。", [("wrap", set())]),
    ("生地でチーズをひと巻きし、端を押さえる。", [("wrap", {"F:チーズ", "F:生地"})]),
])
def test_a_counted_noun_form_of_wrap(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# Session 9: classes left open by webstyle8/dev (docs/analysis-errors-webstyle8.md), each looked for in every
# development corpus.

# The aspect tail of a compound written as two tokens (aspect_tails.tsv; rule 4): 〜きる after a verb's 連用形 is
# "to finish", not 切る cut (webstyle6 m03, webstyle7 r07, webstyle8 n02, webstyle/frozen b11 end with 食べきる);
# 〜すぎる, 〜続ける add no task either, and the first verb keeps its own. 切る alone and 水気をきる stay as they were.

ASPECT_TAILS = [
    ("冷蔵で3日以内に食べきってください。", []),
    ("使いきれない分は冷凍用の袋に入れる。", [("add", set())]),
    ("水気をしっかり絞りきる。", [("drain", {"S:しっかり"})]),
    ("とろみがつくまで混ぜ続ける。", [("mix", set())]),
    ("にんじんを切る。", [("cut", {"F:にんじん"})]),
    ("キャベツの水気をきる。", [("drain", {"F:キャベツ"})]),
    ("煮きったみりんを加える。", [("boil", {"A:みりん"}), ("add", {"A:みりん"})]),
]


@pytest.mark.parametrize("sentence, expected", ASPECT_TAILS)
def test_an_aspect_tail_adds_no_task(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# Two operation verbs written together, the first in its 連用形 (揉み混ぜる, 溶かし入れる): one compound, the first
# verb's operation (rule 4; webstyle8 n02). A 入れ before another verb is a chain with its comma left out, two tasks
# (../shared/recipes puripuri-6: 鍋に入れ混ぜながら).

TWO_TOKEN_COMPOUNDS = [
    ("袋に塩を入れて揉み混ぜる。", [("add", {"A:塩"}), ("knead", set())]),
    ("全体をもみ混ぜたら5分置く。", [("knead", set()), ("rest", {"S:5分"})]),
    ("ひき肉を鍋に入れ混ぜながら炒める。", [("add", {"F:ひき肉", "E:鍋"}), ("mix", set()), ("stir_fry", set())]),
    ("袋に塩を入れて揉んで混ぜる。", [("add", {"A:塩"}), ("knead", set()), ("mix", set())]),
]


@pytest.mark.parametrize("sentence, expected", TWO_TOKEN_COMPOUNDS)
def test_two_verbs_written_together_are_one_compound(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# An intransitive verb of rule 14 in a non-past relative clause describes its head noun (冷蔵庫の一番冷えるところ, the
# coldest spot; webstyle8 c02): no task, and its adverb is not coded (rule 11). The past relative (冷えた牛乳) and the
# temporal clause (冷えたら) still report the operation.

INTRANSITIVE_RELATIVES = [
    ("冷蔵庫の一番冷えるところに置く。", [("transfer", {"E:冷蔵庫"})]),
    ("冷えた牛乳を注ぐ。", [("rest", {"F:牛乳"}), ("pour", {"F:牛乳"})]),
    ("冷えたら切る。", [("rest", set()), ("cut", set())]),
]


@pytest.mark.parametrize("sentence, expected", INTRANSITIVE_RELATIVES)
def test_a_non_past_intransitive_relative_is_no_task(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# A sentence that ends on a container marked へ or に after its last verb, the verb of moving left out (焼いたらお皿へ;
# webstyle8 n06): a complemented transfer to it. A container before a verb stays that verb's; a place that is no
# code (食卓へ) gives nothing.

BARE_DESTINATIONS = [
    ("4分焼いたらお皿へ！", [("bake", {"S:4分"}), ("transfer", {"U:皿"})]),
    ("さっと焼いて器に。", [("bake", {"S:さっと"}), ("transfer", {"U:皿"})]),
    ("焼いたら皿に盛る。", [("bake", set()), ("transfer", {"U:皿"})]),
    ("焼き色がつくまで焼く、フライパンで。", [("bake", {"E:フライパン"})]),
    ("鍋ごと食卓へ！", []),
]


@pytest.mark.parametrize("sentence, expected", BARE_DESTINATIONS)
def test_a_container_with_its_verb_left_out_is_a_transfer(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# A thing named as not used (ラップなしで, ふた無しで: not_objects.tsv, absent; webstyle8 n01) is not coded; the
# same word used is.

ABSENT_THINGS = [
    ("ラップなしでさらに1分加熱する。", [("heat", {"S:1分"})]),
    ("ふた無しで5分焼く。", [("bake", {"S:5分"})]),
    ("塩なしのバターを入れる。", [("add", {"A:バター"})]),
    ("ラップをして1分加熱する。", [("cover", {"U:ラップ"}), ("heat", {"S:1分"})]),
]


@pytest.mark.parametrize("sentence, expected", ABSENT_THINGS)
def test_a_thing_named_as_absent_is_not_coded(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# A lid moved with another verb before it is put on (ふたを少しずらしてのせる; webstyle8 t05 and b07): the を-object of
# the unlisted verb chained before のせる chooses のせる's row, cover (V row 720), as a state's subject does. A food
# spread and put on stays transfer.

LID_PUT_ON_AFTER_ANOTHER_VERB = [
    ("フタを少しずらしてのせ、弱火で20分煮込む。", [("cover", set()), ("simmer", {"C:low", "S:20分"})]),
    ("ふたをずらしてのせて弱火で12分加熱する。", [("cover", set()), ("heat", {"C:low", "S:12分"})]),
    ("キャベツを広げてのせる。", [("transfer", {"F:キャベツ"}), ("transfer", set())]),
]


@pytest.mark.parametrize("sentence, expected", LID_PUT_ON_AFTER_ANOTHER_VERB)
def test_a_lid_moved_then_put_on_is_cover(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# A heat level alone ends the sentence after its last verb, the verb left out (ふたして強火。; webstyle8 c02): a
# complemented heat with that level, as 強火にする. A heat level before a verb stays that verb's.

HEAT_LEVEL_LEFT_ALONE = [
    ("あさりと水を入れたら、ふたして強火。", [("add", {"A:水", "F:浅蜊"}), ("cover", set()), ("heat", {"C:high"})]),
    ("焼いたら強火！", [("bake", set()), ("heat", {"C:high"})]),
    ("弱火で5分焼く。", [("bake", {"C:low", "S:5分"})]),
]


@pytest.mark.parametrize("sentence, expected", HEAT_LEVEL_LEFT_ALONE)
def test_a_heat_level_with_its_verb_left_out_is_heat(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# A past relative clause of the operation just instructed on the same food restates it (rule 13, webstyle7 NOTES 9;
# webstyle8 c02 「…拭き取る。…拭いた鯛は」): no task, its head coded on the main task; on another food it is a task
# (rule 12: ../shared/recipes puripuri-1 「ひと口大に切る。」「半分に切った大葉」, devset 21 「油を切ったツナ」).

RESTATING_RELATIVES = [
    ("鯛の水気を拭き取り、拭いた鯛をラップで包む。", [("wipe", {"F:鯛"}), ("wrap", {"F:鯛", "U:ラップ"})]),
    ("キャベツを拭き、拭いた鯛を包む。", [("wipe", {"F:キャベツ"}), ("wipe", {"F:鯛"}), ("wrap", {"F:鯛"})]),
]


@pytest.mark.parametrize("sentence, expected", RESTATING_RELATIVES)
def test_a_relative_clause_restating_the_last_act(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


def test_a_relative_clause_restates_across_sentences_only_on_the_same_food():
    text = ("テスト\n[ingredients]\n鯛 1尾\n大葉 4枚\n鶏むね肉 1枚\n[steps]\n"
            "1. 鯛の水気を拭く。ここが大事です。拭いた鯛をラップで包む。\n"
            "2. 鶏むね肉をひと口大に切る。\n3. 半分に切った大葉を鶏むね肉にのせる。\n")
    analysis = analyze_text(text)
    tasks = [[(t.operation, sorted(f"{c.type.value}:{c.word}" for c in t.codes)) for s in step.sentences
              for t in s.tasks] for step in analysis.steps]
    assert tasks == [[("wipe", ["F:鯛"]), ("wrap", ["F:鯛", "U:ラップ"])],
                     [("cut", ["F:鶏むね肉"])],
                     [("cut", ["F:大葉"]), ("transfer", ["F:大葉", "F:鶏むね肉"])]]


# A dry cloth (ふきん) is typed by use like a sheet (sheets.tsv; spec section 1): U where it lines a pan, wraps a lid or
# covers (webstyle6 b02, b05; webstyle8 b03, b07 in the development gold, never T there), T as the tool of another
# operation (ふきんで拭く). Paper stays T where it lines to blot.

CLOTHS_BY_USE = [
    ("フライパンにふきんを敷き、器を並べる。", [("transfer", {"E:フライパン", "U:ふきん"}), ("transfer", {"U:皿"})]),
    ("ふたをふきんで包む。", [("wrap", {"U:ふきん"})]),
    ("ふきんで水気を拭く。", [("wipe", {"T:ふきん"})]),
    ("キッチンペーパーを敷いたバットに取り出す。", [("transfer", {"T:キッチンペーパー", "U:バット"}),
                                                ("transfer", {"U:バット"})]),
]


@pytest.mark.parametrize("sentence, expected", CLOTHS_BY_USE)
def test_a_cloth_is_typed_by_use(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# A noun UniDic marks adverbial (副詞可能: まま, うち) ends its phrase, so the adjective after it is the S adverb (袋の
# まま軽くもむ; webstyle8 c05), not the tail of a compound adjective as in 彩りよく.

ADVERB_AFTER_AN_ADVERBIAL_NOUN = [
    ("麺は袋のまま軽く揉む。", [("knead", {"S:軽く", "F:麺"})]),
    ("そのまま軽く混ぜる。", [("mix", {"S:軽く"})]),
    ("彩りよく盛り付ける。", [("transfer", set())]),
]


@pytest.mark.parametrize("sentence, expected", ADVERB_AFTER_AN_ADVERBIAL_NOUN)
def test_an_adverb_after_an_adverbial_noun_is_s(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# A topic (は) and a medium (で) written before a state clause (〜になるまで, 色が変わるまで) belong to the main verb:
# the state holds neither (webstyle8 b07 「バナナはフォークの背でなめらかになるまでつぶす」, t07 「…湯で色が変わるまで
# ゆでる」). The state's own subject is still not coded.

BEFORE_A_STATE_CLAUSE = [
    ("バナナはフォークの背でなめらかになるまでつぶす。", [("crush", {"F:バナナ", "T:フォーク"})]),
    ("じゃがいもは塩を入れた湯で柔らかくなるまでゆでる。", [("add", {"A:塩", "A:湯"}),
                                                        ("parboil", {"A:湯", "F:じゃがいも"})]),
    ("玉ねぎがしんなりするまで炒める。", [("stir_fry", set())]),
]


@pytest.mark.parametrize("sentence, expected", BEFORE_A_STATE_CLAUSE)
def test_a_topic_before_a_state_clause_is_the_main_verbs(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# Taking the foam off the top (表面の泡を取り除く, すくい取る) is skim like アクを取る (rule 15; V rows 160, 372-374 with the
# object 泡; webstyle6 m03, webstyle8 b03, b07). A row's object condition reads a topic (泡は, アクは) as the object in a
# clause with no を-object; ヘタは取り除く stays trim.

FOAM_SKIMMED = [
    ("表面の泡はスプーンで取り除く。", [("skim", {"T:スプーン"})]),
    ("表面の泡をスプーンで取り除く。", [("skim", {"T:スプーン"})]),
    ("アクはていねいに取り除く。", [("skim", {"S:丁寧に"})]),
    ("へたは取り除く。", [("trim", set())]),
]


@pytest.mark.parametrize("sentence, expected", FOAM_SKIMMED)
def test_foam_taken_off_is_skim(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# Sound words of manner in casual writing (spec 3a rule 7, S): one drawn out by marks UniDic splits off (じゅわ〜っと,
# ふわーっと), one said twice (ざっくざっく) and one UniDic reads as a noun before と and a verb (グワーッと) are each one S
# code as written; the plain ones (ぎゅっと, さっと) stay as they were.

SOUND_WORDS = [
    ("じゅわ〜っと焼く。", [("bake", {"S:じゅわ〜っと"})]),
    ("ふわーっと混ぜる。", [("mix", {"S:ふわーっと"})]),
    ("ざっくざっく混ぜる。", [("mix", {"S:ざっくざっく"})]),
    ("グワーッと混ぜる。", [("mix", {"S:グワーッと"})]),
    ("ぎゅっと絞る。", [("drain", {"S:ぎゅっと"})]),
    ("さっと炒める。", [("stir_fry", {"S:さっと"})]),
]


@pytest.mark.parametrize("sentence, expected", SOUND_WORDS)
def test_a_drawn_out_or_doubled_sound_word_is_one_s(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


def test_a_howto_tip_among_steps_joins_the_step_before(tmp_path):
    """A HowToTip written between HowToSteps (schema.org: a note in the instructions, shown unnumbered) is a sentence
    of the step before it, not a step of its own; a tip before any step stays a step."""
    document = {"@context": "https://schema.org", "@type": "Recipe", "name": "玉ねぎ炒め",
                "recipeIngredient": ["玉ねぎ 1個", "塩 少々"],
                "recipeInstructions": [
                    {"@type": "HowToTip", "text": "玉ねぎは新玉ねぎでもよい。"},
                    {"@type": "HowToStep", "text": "玉ねぎを薄切りにする。"},
                    {"@type": "HowToTip", "text": "繊維に沿って切ると食感が残ります。"},
                    {"@type": "HowToStep", "text": "鍋で玉ねぎを炒める。"},
                    {"@type": "HowToSection", "name": "仕上げ", "itemListElement": [
                        {"@type": "HowToStep", "text": "塩をふる。"},
                        {"@type": "HowToTip", "text": "塩はお好みで調整してください。"}]}]}
    path = tmp_path / "tamanegi.json"
    path.write_text(json.dumps(document, ensure_ascii=False), encoding="utf-8")
    steps = read_recipe(path).steps
    assert [s.text for s in steps] == ["玉ねぎは新玉ねぎでもよい。", "玉ねぎを薄切りにする。\n繊維に沿って切ると食感が残ります。",
                                       "鍋で玉ねぎを炒める。", "塩をふる。\n塩はお好みで調整してください。"]


# Listed verbs in another sense (rule 15, webstyle7 NOTES 11a): splitting a food in halves (縦半分に割る, V row 725) is a
# cut, as 小房に分ける; separating the solids from their liquid (実とシロップに分ける, V row 726) drains the liquid off.
# 卵を割る stays crack and 小房に分ける cut.

SPLIT_AND_SEPARATED = [
    ("ごぼうは5cm長さに切って縦半分に割る。", [("cut", {"F:牛蒡"}), ("cut", set())]),
    ("パンを半分に割って焼く。", [("cut", {"F:パン"}), ("bake", set())]),
    ("卵を割って混ぜる。", [("crack", {"F:卵"}), ("mix", set())]),
    ("フルーツ缶は実とシロップに分けておく。", [("drain", {"F:フルーツ缶"})]),
    ("ブロッコリーを小房に分ける。", [("cut", {"F:ブロッコリー"})]),
]


@pytest.mark.parametrize("sentence, expected", SPLIT_AND_SEPARATED)
def test_split_in_halves_is_cut_and_separated_from_syrup_is_drain(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected
