"""Patterns of real recipe pages that the session-8 blind corpus (webstyle8: a camp cook, a translated foreign-cuisine
site, a baby-food / elder-care dietitian site, SNS posts; opened for development in session 8) showed the analysis
missing: one named pattern per block, each backed by a vocab row or a small rule, with positive and negative cases
side by side (docs/analysis-errors-webstyle8.md gives the error classes and their counts).

Every sentence here was written for these tests; the corpus only showed which class of writing to look for.
"""

from __future__ import annotations

import json

import pytest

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
