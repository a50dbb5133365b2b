"""Error classes of webstyle10/dev and the corpora that share them (session 11): each block serves a general pattern,
with positive and negative cases side by side (docs/analysis-errors-session11.md gives the classes, their counts,
where each occurs, and the gold files that disagree).

Every sentence here was written for these tests; the corpora only showed which class of writing to look for.
"""

from __future__ import annotations

import pytest

from kitchen_planner.analysis.pipeline import analyze_text
from tests.test_stage_tables import stages, tasks_of  # noqa: F401 (a fixture)


def _steps(ingredients: list[str], steps: list[str]) -> list[list[tuple[str, set[str]]]]:
    """Each step's tasks as (operation, {TYPE:word or TYPE:word@ref}) of a whole recipe."""
    text = "テスト\n[ingredients]\n" + "\n".join(ingredients) + "\n[steps]\n" + \
        "".join(f"{n}. {step}\n" for n, step in enumerate(steps, 1))
    analysis = analyze_text(text)
    return [[(t.operation, {f"{c.type.value}:{c.surface}" for c in t.codes}) for t in step.tasks]
            for step in analysis.steps]


# --------------------------------------------------------------------------
# A reference inside a list that another reference opened names its own food only (spec 3a rule 10: a reference that
# introduces a list applies to each food of it; 「1の玉ねぎ、2のパン粉、卵、こしょう」 has two references, so the foods after
# the second are plain members; webstyle9 dev e04 step 3, webstyle10 dev k03 step 5). One reference before a list
# still reaches every food of it.

REFERENCE_LISTS = [
    ("1の玉ねぎ、2のパン粉、卵、塩を加えて混ぜる。",
     [("add", {"F:玉ねぎ@1", "F:パン粉@2", "F:卵", "A:塩"}), ("mix", set())]),
    ("2の豚肉と3のじゃがいも、にんじんを炒める。", [("stir_fry", {"F:豚肉@2", "F:じゃがいも@3", "F:にんじん"})]),
    # negatives: one reference opens the list, and every food of it is that step's
    ("2のキャベツ、玉ねぎ、にんじんを加える。", [("add", {"F:キャベツ@2", "F:玉ねぎ@2", "F:にんじん@2"})]),
    ("1の玉ねぎと2のじゃがいもを炒める。", [("stir_fry", {"F:玉ねぎ@1", "F:じゃがいも@2"})]),
]


@pytest.mark.parametrize("sentence, expected", REFERENCE_LISTS)
def test_second_reference_of_a_list_names_its_own_food(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# A sheet or cookware named with は/を and a negated verb (ラップはしないで, ラップをせずに, アルミホイルはかけずに) is not
# used: no code (vocab/phrases/not_objects.tsv, unused; the なし form, ラップなしで, is the row absent: webstyle8 dev n01
# step 2, webstyle10 dev s07 step 6). The sheet that is put on stays a cover with its U code.

NEGATED_SHEETS = [
    ("ラップはしないで、電子レンジで1分加熱する。", [("microwave", {"E:電子レンジ", "S:1分"})]),
    ("ラップをせずにレンジで2分加熱する。", [("microwave", {"E:電子レンジ", "S:2分"})]),
    ("アルミホイルはかけずにオーブンで焼く。", [("bake", {"E:オーブン"})]),
    # negatives: the sheet is used
    ("ラップをして電子レンジで2分加熱する。", [("cover", {"U:ラップ"}), ("microwave", {"E:電子レンジ", "S:2分"})]),
    ("ボウルはしっかり洗う。", [("wash", {"U:ボウル", "S:しっかり"})]),
]


@pytest.mark.parametrize("sentence, expected", NEGATED_SHEETS)
def test_sheet_named_as_not_used_is_not_coded(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# A sauce or syrup the recipe says it makes (黒みつを作る, ドレッシングを作ります: vocab/phrases/making_words.tsv) is its
# intermediate product, F (spec section 1: F is every other food, including intermediate products; a recipe's own
# たれ); a bought one, named by an ingredient line, stays A (webstyle/frozen a19 step 3, webstyle10 dev v07 step 9).

def test_sauce_the_recipe_makes_is_an_intermediate_product():
    made = _steps(["黒砂糖 40g", "水 40ml", "牛乳 200ml"],
                  ["小鍋に黒砂糖と水を入れて煮詰め、黒みつを作る。", "冷ました黒みつを牛乳にかける。"])
    assert made[1] == [("rest", {"F:黒みつ"}), ("pour", {"F:黒みつ", "F:牛乳"})]
    bought = _steps(["黒みつ 大さじ2", "牛乳 200ml"], ["牛乳を温める。", "黒みつを牛乳にかける。"])
    assert bought[1] == [("pour", {"A:黒みつ", "F:牛乳"})]
    not_made = _steps(["黒砂糖 40g", "牛乳 200ml"], ["牛乳を温める。", "黒蜜を牛乳にかけて混ぜる。"])
    assert not_made[1] == [("pour", {"A:黒蜜", "F:牛乳"}), ("mix", set())]


# --------------------------------------------------------------------------
# An optional clause inside a sentence with another action is kept (spec 3a rule 8), and the subject of its
# 〜があれば is what the verb after it acts on, as a temporal clause's subject is (アクが出たら取る: skim): 背ワタがあれば
# 取る is the trim of 取る (webstyle10 dev d05 step 1; webstyle9 dev l06 step 2 writes the same with no other action, a
# sentence dropped as conditional). A clause with its own を-object keeps its own row.

OPTIONAL_SUBJECTS = [
    ("えびは殻をむき、背ワタがあれば取る。", [("peel", {"F:海老"}), ("trim", set())]),
    ("アクが出れば取る。", [("skim", set())]),
    # negatives: the clause after the condition names its own object or destination
    ("水が足りなければ水を足す。", [("add", {"A:水"})]),
    ("皮が固ければ氷水に取る。", [("transfer", {"A:氷水"})]),
]


@pytest.mark.parametrize("sentence, expected", OPTIONAL_SUBJECTS)
def test_subject_of_an_optional_clause_is_the_object_after_it(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# A は-topic before a time clause of a transitive verb (加える直前に, 焼く前に) is the main clause's too, as before a
# reason clause (session 10 class 6); the time clause's own を-object is not (webstyle10 dev k04 step 9).

TOPIC_THROUGH_TIME_CLAUSE = [
    ("牛乳は加える直前によく混ぜる。", [("mix", {"F:牛乳", "S:よく"})]),
    ("卵は焼く前に室温に戻す。", [("transfer", {"F:卵"})]),
    # negative: the を-object belongs to the time clause
    ("豚肉を焼く前に塩をふる。", [("sprinkle", {"A:塩"})]),
]


@pytest.mark.parametrize("sentence, expected", TOPIC_THROUGH_TIME_CLAUSE)
def test_topic_reaches_past_a_time_clause(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# Verb rows (vocab/V.tsv): 〜火に戻す returns the heat to a level, [heat, C:…] (spec section 3: every 〜火にする is heat;
# webstyle10 NOTES 9), while 室温に戻す stays the listed 戻す; the exact synonyms 洗浄する (wash) and 配缶する (移す into
# food cans: transfer) of 業務用 manuals (spec 3a rule 15). 大きく is a manner of a flip as of a mix (vocab/S.tsv), not the
# size of a cut.

VERB_ROWS = [
    ("弱火に戻し、生地を流し入れる。", [("heat", {"C:low"}), ("pour", {"F:生地"})]),
    ("中火に戻して3分焼く。", [("heat", {"C:medium"}), ("bake", {"S:3分"})]),
    ("じゃがいもは流水で洗浄する。", [("wash", {"F:じゃがいも", "A:流水"})]),
    ("容器に配缶する。", [("transfer", {"U:容器"})]),
    ("途中で2回、大きく返す。", [("flip", {"S:2回", "S:大きく"})]),
    # negatives
    ("バターは室温に戻す。", [("transfer", {"A:バター"})]),
    ("玉ねぎを大きく切る。", [("cut", {"F:玉ねぎ"})]),
]


@pytest.mark.parametrize("sentence, expected", VERB_ROWS)
def test_verb_rows_of_session11(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# Cookware of 業務用 kitchens (vocab/E.tsv, U.tsv): 寸胴鍋 and 回転釜 are pots, スチコン an oven, ホテルパン a tray,
# 食缶 and 保温ジャー containers, シノワ a strainer, ミキサーボウル a bowl (not the mixer): each is read whole, no shorter
# word inside it (鍋 of 寸胴鍋, パン of ホテルパン, ミキサー of ミキサーボウル).

COOKWARE = [
    ("寸胴鍋で3分下茹でする。", [("parboil", {"E:鍋", "S:3分"})]),
    ("回転釜を強火で熱する。", [("heat", {"E:鍋", "C:high"})]),
    ("ミキサーボウルにひき肉と塩を入れる。", [("add", {"U:ボウル", "F:ひき肉", "A:塩"})]),
    ("ホテルパンに移す。", [("transfer", {"U:バット"})]),
    ("保温ジャーに移す。", [("transfer", {"U:容器"})]),
    ("シノワで漉す。", [("drain", {"U:裏ごし器"})]),
    # negative: the mixer itself stays E
    ("ミキサーにかける。", [("mix", {"E:ミキサー"})]),
]


@pytest.mark.parametrize("sentence, expected", COOKWARE)
def test_commercial_kitchen_cookware(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


def test_cookware_codes_keep_the_word_as_written():
    """The scorer matches a code by its word or its surface: 寸胴鍋 is E:鍋 written 寸胴鍋, not a 鍋 inside it."""
    steps = _steps(["しらたき 300g"], ["しらたきは寸胴鍋で3分下茹でする。"])
    assert steps[0] == [("parboil", {"F:しらたき", "E:寸胴鍋", "S:3分"})]


# --------------------------------------------------------------------------
# An adverb of manner or degree before the food is an S code of the operation (spec 3a rule 7 codes it wherever it
# stands): 薄くごま油を塗る, ときどき煮汁をかける (webstyle/dev a13 step 4, webstyle7 h03 step 3, webstyle9 q01 step 5). The
# paper's sorting rule 1, which dropped every S written before an A or F, now drops only an adverb no table lists
# (inferred: どっさり塩を足す); what it kept out of the S table's words stays out by the spec's own lines: a quantity of
# the food (ひたひたの水, ひたひたになるぐらいの水: rule 7's quantities, rule 11's adverbs of a description) and an S word
# outside the operations it qualifies (適当に of an add: vocab/S.tsv ops).

ADVERBS_BEFORE_FOODS = [
    ("薄くごま油を塗る。", [("spread", {"A:ごま油", "S:薄く"})]),
    ("ときどき煮汁をかける。", [("pour", {"F:煮汁", "S:時々"})]),
    ("軽く塩をふる。", [("sprinkle", {"A:塩", "S:軽く"})]),
    # negatives: a quantity or description of the food, and an S word of another operation
    ("ひたひたの水で煮る。", [("simmer", {"A:水"})]),
    ("キャベツとひたひたになるぐらいの水を鍋に入れる。", [("add", {"F:キャベツ", "A:水", "E:鍋"})]),
    ("適当に紹興酒も入れる。", [("add", {"A:紹興酒"})]),
    # an adverb no table lists, before the food: the paper's sorting rule 1 still drops it
    ("どっさり塩を足す。", [("add", {"A:塩"})]),
]


@pytest.mark.parametrize("sentence, expected", ADVERBS_BEFORE_FOODS)
def test_adverb_before_a_food_is_an_s_code(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected
