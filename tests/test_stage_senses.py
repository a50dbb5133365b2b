"""Error classes that held on the recipes in view but not on unseen pages (session 5): one named pattern per
block, each backed by a vocab row, with positive and negative cases side by side.

Every sentence here was written for these tests in the style of real recipe pages; the development corpora
only showed which class to look for.
"""

from __future__ import annotations

import pytest

from tests.test_stage_tables import INGREDIENTS, reason_of, stages, tasks_of  # noqa: F401 (a fixture)

from kitchen_planner.analysis.pipeline import analyze_text
from kitchen_planner.types import Exclusion

# --------------------------------------------------------------------------
# A verb whose object gives it another sense (vocab/phrases/object_senses.tsv; spec 3a rules 15, 2b):
# 時間をかける is taking time, not pouring; the verb gives no task, its S/T words go to the next task.

OBJECT_SENSES = [
    ("玉ねぎは時間をかけてじっくり炒める。", [("stir_fry", {"S:じっくり", "F:玉ねぎ"})]),
    ("ひと手間かけて豚肉の筋を切る。", [("cut", {"F:豚肉"})]),
    ("焼き上がったら家族に声をかけて皿に盛る。", [("bake", set()), ("transfer", {"U:皿"})]),
    ("豚肉に小麦粉をまぶし、余分な粉を軽くはたく。", [("sprinkle", {"F:豚肉", "F:小麦粉"})]),  # はたく is 叩く
    # negatives: with a food as object かける is pour; with ラップ it is cover (V rows); 叩く a food is crush
    ("きゅうりを麺棒でたたく。", [("crush", {"F:きゅうり", "T:麺棒"})]),
    ("豚肉に牛乳をかける。", [("pour", {"F:豚肉", "F:牛乳"})]),
    ("ラップをかけて休ませる。", [("cover", {"U:ラップ"}), ("rest", set())]),
]


@pytest.mark.parametrize("sentence, expected", OBJECT_SENSES)
def test_an_object_that_gives_a_verb_another_sense_cancels_its_task(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


def test_a_sentence_of_only_an_idiom_with_a_listed_verb_gives_no_task(stages):
    assert tasks_of(stages, "ここはしっかり時間をかけて。") == []
    assert reason_of(stages, "ここはしっかり時間をかけて。") is not None


# --------------------------------------------------------------------------
# こそげる is peel only on a skin or a food (V rows 512, 693: when object:皮 / object-type:F); scraping the pan
# (鍋底, うまみ, 焦げ) is no operation of section 3 (spec 3a rule 15). 鍋底 (the pot's bottom, a place on it) is no E
# code since session 8 (webstyle5/dev n03 and webstyle7/dev r04 code nothing for it).

SCRAPING = [
    ("ごぼうの皮を包丁の背でこそげる。", [("peel", {"F:牛蒡", "T:包丁"})]),
    ("にんじんは包丁の背でこそげて洗う。", [("peel", {"F:にんじん", "T:包丁"}), ("wash", set())]),
    ("木べらで鍋底をこそげるようにして玉ねぎを炒める。", [("stir_fry", {"T:木べら", "F:玉ねぎ"})]),
    ("鍋底のうまみを木べらでこそげて溶かす。", [("dissolve", {"T:木べら"})]),
]


@pytest.mark.parametrize("sentence, expected", SCRAPING)
def test_scraping_is_peel_only_on_a_skin_or_a_food(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# A verb before a time noun of vocab/phrases/clause_endings.tsv (焼く直前に, 盛る寸前に) says when the next
# action happens: no task of its own (spec 3a rule 5).

@pytest.mark.parametrize("sentence, expected", [
    ("焼く直前に豚肉に塩をふる。", [("sprinkle", {"F:豚肉", "A:塩"})]),
    ("盛り付ける寸前にチーズをのせる。", [("transfer", {"F:チーズ"})]),
    ("豚肉を焼き、直前に塩をふる。", [("bake", {"F:豚肉"}), ("sprinkle", {"A:塩"})]),  # the noun alone: no clause
])
def test_a_verb_before_a_time_noun_is_no_task(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# The foods of a condition (〜ようなら, 〜場合は: vocab/phrases/conditionals.tsv, scope sentence) are a state
# described, not objects of the action after it (spec 3a rule 2b).

@pytest.mark.parametrize("sentence, expected", [
    ("玉ねぎを炒め、豚肉が固いようなら牛乳を足す。", [("stir_fry", {"F:玉ねぎ"}), ("add", {"F:牛乳"})]),
    ("豚肉を焼き、煮汁が減ってしまうようなら水を足す。", [("bake", {"F:豚肉"}), ("add", {"A:水"})]),
    # the condition's tool or place still goes to the next task (rule 5); the action's own foods stay
    ("玉ねぎを炒め、焦げる場合は鍋に牛乳を足す。", [("stir_fry", {"F:玉ねぎ"}), ("add", {"E:鍋", "F:牛乳"})]),
])
def test_the_foods_of_a_condition_are_not_coded_on_the_action(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# A heading word after 「…の」 on a step's first line (牛肉の下ごしらえ: vocab/phrases/headings.tsv) is a step
# title, not a list of foods to add (spec 3a rule 9; no complemented V').

def _first_step(step: str):
    text = "テスト\n[ingredients]\n" + "\n".join(INGREDIENTS) + "\n[steps]\n1. " + step + "\n2. 皿に盛る。\n"
    return analyze_text(text).steps[0]


def test_a_food_with_a_heading_word_is_a_title():
    step = _first_step("豚肉の下ごしらえ\n豚肉は一口大に切り、塩をふる。")
    assert [(s.text, s.excluded) for s in step.sentences] == [
        ("豚肉の下ごしらえ", Exclusion.NOT_PROCEDURE), ("豚肉は一口大に切り、塩をふる。", None)]
    assert [t.operation for t in step.tasks] == ["cut", "sprinkle"]


def test_a_line_naming_only_foods_is_still_a_complemented_add():
    step = _first_step("玉ねぎとにんじん\n鍋で煮る。")
    first = step.sentences[0]
    assert first.excluded is None and [(t.operation, t.complemented) for t in first.tasks] == [("add", True)]


# --------------------------------------------------------------------------
# A time noun before に、 (煮込む間に、 その間に、: vocab/phrases/clause_endings.tsv, time) is no elided
# cut style of a parallel construction (半分に、にんにくは…: rule 4): no extra task.

@pytest.mark.parametrize("sentence, expected", [
    ("豚肉を煮込んでいる間に、キャベツは小房に分ける。", [("cut", {"F:キャベツ"})]),
    ("その間に、キャベツはざく切りにする。", [("cut", {"F:キャベツ"})]),
    # the elided verb of a real parallel construction is still one task per phrase
    ("しいたけは石づきを取って半分に、キャベツはざく切りにする。",
     [("trim", {"F:しいたけ"}), ("cut", set()), ("cut", {"F:キャベツ"})]),
])
def test_a_time_noun_before_a_comma_is_no_elided_phrase(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# 水けを(しっかり)きる: UniDic reads きり after an adverb as the particle 〜きり; it is respelled 切り
# (vocab/phrases/respellings.tsv) except after a noun (一度きり), and the を-object 水け is a spelling of
# 水気 in the drain row of 切る (V row 388, when object:…).

def _tasks(step: str):
    text = "テスト\n[ingredients]\n" + "\n".join(INGREDIENTS) + "\n[steps]\n1. " + step + "\n"
    return [(t.operation, {f"{c.type.value}:{c.word}" for c in t.codes}) for t in analyze_text(text).steps[0].tasks]


@pytest.mark.parametrize("step, expected", [
    ("キャベツは水けをしっかりきり、皿に盛る。", [("drain", {"F:キャベツ", "S:しっかり"}), ("transfer", {"U:皿"})]),
    ("キャベツは汁けをよくきる。", [("drain", {"F:キャベツ", "S:よく"})]),
    ("キャベツは水けをきる。", [("drain", {"F:キャベツ"})]),
    ("豚肉は一度きり返す。", [("flip", {"F:豚肉"})]),  # 〜きり after a noun: no cut
])
def test_a_kana_verb_read_as_a_particle_is_respelled(step, expected):
    assert _tasks(step) == expected


# --------------------------------------------------------------------------
# A ば-condition set off by a comma (セロリがあれば、…: vocab/phrases/conditionals.tsv, framing) governs the
# rest of the sentence; without the comma it covers its own clause (spec 3a rule 8).

@pytest.mark.parametrize("sentence, expected", [
    ("キャベツがあれば、芯を取ってざく切りにする。", Exclusion.CONDITIONAL),
    ("豚肉が固ければ、牛乳を足して煮る。", Exclusion.CONDITIONAL),
    ("あればキャベツを加える。", Exclusion.CONDITIONAL),
    # another action before the condition keeps the sentence
    ("豚肉を焼き、固ければ、牛乳を足して煮る。", None),
    # a judgement of the cook (conditionals.tsv: と感じたら, と思ったら) governs the sentence like もし…ければ
    ("味が薄いと感じたら塩を足す。", Exclusion.CONDITIONAL),
    ("豚肉を焼き、固いと思ったら牛乳を足す。", None),
    ("キャベツを入れたら塩を足す。", None),  # a temporal clause is no condition (spec 2)
])
def test_a_condition_set_off_by_a_comma_governs_the_rest(stages, sentence, expected):
    assert reason_of(stages, sentence) is expected


def test_without_the_comma_the_option_covers_its_own_clause_only(stages):
    extractor, sequencer = stages
    result = sequencer.sequence(extractor.extract("大きければ一口大に切り、鍋に入れる。"))
    assert [t.operation for t in result.tasks] == ["cut", "add"] and not result.conditional


# --------------------------------------------------------------------------
# A ※ note (※ then a word, not a particle) is advice even when worded as an instruction (spec 3a rule 8);
# ※の材料 is a group mark.

@pytest.mark.parametrize("sentence, expected", [
    ("※途中で一度、煮汁を全体に回しかけてください。", Exclusion.COMMENT),
    # a note's alternative under a condition is conditional (also a remedy for a shortage, 〜が少なくなったら:
    # conditionals.tsv, test_stage_exclusions7); 〜場合でも (even if) is a concession, no condition
    ("※途中で煮汁が少なくなったら、水を足してください。", Exclusion.CONDITIONAL),
    ("＊豚肉で作る場合は、キャベツと同じタイミングで炒めてください。", Exclusion.CONDITIONAL),
    ("※すぐに食べる場合でも、10分ほど置くだけでずいぶん違います。", Exclusion.COMMENT),
    ("※ 牛乳は温めておくと混ざりやすい。", Exclusion.COMMENT),
    ("※の材料を加える。", None),
])
def test_a_note_line_is_advice(stages, sentence, expected):
    assert reason_of(stages, sentence) is expected


# --------------------------------------------------------------------------
# A food the recipe makes (ソースを作る, たれ作り: vocab/phrases/making_words.tsv, or a step headed by the word)
# is the made intermediate when named later (F:ソース), not the one ingredient whose name ends with it.

def _last_step_codes(ingredients: str, steps: str):
    analysis = analyze_text("テスト\n[ingredients]\n" + ingredients + "\n[steps]\n" + steps + "\n")
    return [(t.operation, [f"{c.type.value}:{c.word}" for c in t.codes]) for t in analysis.steps[-1].tasks]


def test_a_made_sauce_is_not_the_ingredient_whose_name_ends_with_it():
    assert _last_step_codes("豚肉 200g\n中濃ソース 大さじ3\nケチャップ 大さじ2",
                            "1. ソースを作る 中濃ソースとケチャップを混ぜる。\n2. 器に豚肉を盛ってソースをかける。") == \
        [("transfer", ["U:皿", "F:豚肉"]), ("pour", ["F:ソース"])]


def test_a_sauce_the_recipe_does_not_make_is_the_bottled_one():
    assert _last_step_codes("豚肉 200g\n中濃ソース 大さじ3",
                            "1. 豚肉を焼く。\n2. 器に豚肉を盛ってソースをかける。") == \
        [("transfer", ["U:皿", "F:豚肉"]), ("pour", ["A:中濃ソース"])]


# --------------------------------------------------------------------------
# A step reference as the subject of an intransitive temporal clause (3が冷めたら: spec 3a rules 10, 14) is
# coded on that clause's task; a state clause (2が色づいたら, rule 2b) still codes nothing.

@pytest.mark.parametrize("sentence, expected", [
    ("3が冷めたら、4を加えて混ぜる。", [("rest", {"F:@3"}), ("add", {"F:@4"}), ("mix", set())]),
    ("2が溶けたら火を止める。", [("dissolve", {"F:@2"}), ("heat_off", set())]),
    ("2が色づいたら裏返す。", [("flip", set())]),
])
def test_a_step_reference_as_a_subject(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# A verb in no table in 〜ながら form (伝わせながら, 押さえながら) is a manner of the main action, done to the
# same food: its を-object (also 牛乳の半量を) is the main verb's object (rules 2, 2b); a subject is not.

@pytest.mark.parametrize("sentence, expected", [
    ("牛乳の半量を菜箸に伝わせながら回し入れる。", [("pour", {"F:牛乳", "T:菜箸"})]),
    ("豚肉をヘラで押さえながら焼く。", [("bake", {"F:豚肉", "T:ヘラ"})]),
    ("鍋をゆすりながら煮る。", [("simmer", {"E:鍋"})]),
    # without ながら the food of a verb in no table is not coded (rule 2b)
    ("豚肉をヘラで押さえて焼く。", [("bake", {"T:ヘラ"})]),
])
def test_a_manner_verb_with_nagara_passes_its_food_on(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# A compound verb that is a word of its own (繰り返す: repeat; vocab/phrases/own_compounds.tsv) is not the
# operation of its second part (返す: flip) (spec 3a rules 4, 15).

@pytest.mark.parametrize("sentence, expected", [
    ("これをもう一度繰り返す。", []),
    ("豚肉をひっくり返す。", [("flip", {"F:豚肉"})]),  # a listed compound stays listed
])
def test_a_compound_of_its_own_is_no_operation(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# A hypothetical clause (〜ば, 〜と) whose consequence is the dish done (の完成, 出来上がり: vocab/phrases/
# not_procedure.tsv, end) is the last instruction, not an explanation (spec 2: a sentence with an action is
# kept); a consequence that is no completion still makes it a remark.

@pytest.mark.parametrize("sentence, expected, reason", [
    ("キャベツを器に盛れば完成です。", [("transfer", {"U:皿", "F:キャベツ"})], None),
    ("チーズをのせると出来上がり！", [("transfer", {"F:チーズ"})], None),
    ("小さめに切ると火の通りが早い。", [], Exclusion.COMMENT),
])
def test_a_clause_whose_consequence_is_completion_is_an_instruction(stages, sentence, expected, reason):
    assert tasks_of(stages, sentence) == expected
    assert reason_of(stages, sentence) is reason


# --------------------------------------------------------------------------
# A compound verb UniDic reads as one noun before する (こすり洗いする, 手洗いする) is one task: its first
# verb's operation where it has one, else its last part's (spec 3a rule 4); a noun of no listed verb
# (炒め物にする) stays no task.  たわし is a hand tool (T row 43).

@pytest.mark.parametrize("sentence, expected", [
    ("キャベツはたわしでこすり洗いし、ざく切りにする。", [("wash", {"F:キャベツ", "T:たわし"}), ("cut", set())]),
    ("キャベツは手洗いする。", [("wash", {"F:キャベツ"})]),
    ("キャベツはもみ洗いする。", [("knead", {"F:キャベツ"})]),  # the first verb 揉む has an operation
    ("キャベツは炒め物にする。", []),
])
def test_a_compound_verb_read_as_a_noun_before_suru(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# A food's part (vocab/phrases/food_parts.tsv: 茎, 葉) named after 「food の」 is one food, not two codes; alone it
# is a code of its own.  A part spelled with its food as one vocabulary form (キャベツの芯) still selects the
# verb's sense by the part (芯を取る is trim: V row 144, when object:…).

@pytest.mark.parametrize("sentence, expected", [
    ("鍋にキャベツの茎を入れて炒め、葉を加えてさっと炒める。",
     [("add", {"E:鍋", "F:キャベツ"}), ("stir_fry", set()), ("add", {"F:葉"}), ("stir_fry", {"S:さっと"})]),
    ("キャベツは茎を切る。", [("cut", {"F:キャベツ", "F:茎"})]),
    ("キャベツの芯を取る。", [("trim", {"F:キャベツ"})]),
])
def test_a_part_of_a_food(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


def test_one_mention_is_one_code_when_an_ingredient_is_listed_twice():
    text = "テスト\n[ingredients]\n酢、しょうゆ、ラー油 各適量\nしょうゆ 大さじ1\n[steps]\n1. 酢、しょうゆ、ラー油を合わせる。\n"
    tasks = analyze_text(text).steps[0].tasks
    assert [(t.operation, [f"{c.type.value}:{c.word}" for c in t.codes]) for t in tasks] == \
        [("mix", ["A:酢", "A:しょうゆ", "A:ラー油"])]


# --------------------------------------------------------------------------
# A heading word fused to the text where UniDic reads the next code word as its suffix (盛り付け|器に盛る:
# headings.tsv, spec 3a rule 9) is still split off as the step's title.

def test_a_fused_heading_before_a_code_word_read_as_a_suffix():
    step = _first_step("盛り付け器に盛り、チーズを散らす。")
    assert [(s.text, s.excluded) for s in step.sentences] == [
        ("盛り付け", Exclusion.NOT_PROCEDURE), ("器に盛り、チーズを散らす。", None)]
    assert [t.operation for t in step.tasks] == ["transfer", "sprinkle"]


# --------------------------------------------------------------------------
# A temporal clause of a verb that names an operation's result (戻したら after 水につけて戻す: result_verbs.tsv)
# restates that operation when it was the one instructed just before (spec 3a rule 13): no task of its own.

def test_a_temporal_clause_of_a_result_verb_restates_the_operation_before():
    step = _first_step("しいたけは水につけて戻す。戻したら軸を取り、薄切りにする。")
    assert [t.operation for t in step.tasks] == ["marinate", "trim", "cut"]


def test_with_another_operation_before_a_result_verb_is_its_own_task():
    step = _first_step("しいたけを炒める。ボウルに戻したら塩をふる。")
    assert [t.operation for t in step.tasks] == ["stir_fry", "transfer", "sprinkle"]


def test_a_heading_word_done_as_a_verb_is_a_title():
    step = _first_step("下ごしらえをする\n豚肉は一口大に切る。")
    assert [(s.text, s.excluded) for s in step.sentences] == [
        ("下ごしらえをする", Exclusion.NOT_PROCEDURE), ("豚肉は一口大に切る。", None)]


# --------------------------------------------------------------------------
# Step labels of real pages (STEP1, Step 2:, ステップ3, 手順4) number a step like 「1.」 (the reader); 手順1の…
# (a particle after the number) is a step reference in the text, not a label.

def test_step_labels_number_the_steps():
    from kitchen_planner.analysis.reader import parse_recipe_text
    recipe = parse_recipe_text("テスト\n[材料]\n豚肉 100g\n[作り方]\nSTEP1 豚肉を切る。\nStep 2: 豚肉を焼く。\n"
                               "ステップ３　器に盛る。\n手順1の豚肉に塩をふる。\n", "<labels>")
    assert [(s.n, s.text) for s in recipe.steps] == [
        (1, "豚肉を切る。"), (2, "豚肉を焼く。"), (3, "器に盛る。\n手順1の豚肉に塩をふる。")]


# --------------------------------------------------------------------------
# Session 6. Intransitive verbs of stir_fry, parboil and simmer (炒まる, 茹だる, 煮上がる, 炊ける) are tasks in a
# temporal clause after another operation (spec 3a rules 13, 14: intransitive_verbs.tsv); right after their own
# operation they restate it.

INTRANSITIVES = [
    ("玉ねぎを炒め、塩をふる。炒まったら皿に取り出す。",
     [("stir_fry", {"F:玉ねぎ"}), ("sprinkle", {"A:塩"}), ("stir_fry", set()), ("transfer", {"U:皿"})]),
    ("玉ねぎを炒める。炒まったら豚肉を加える。", [("stir_fry", {"F:玉ねぎ"}), ("add", {"F:豚肉"})]),
    ("塩をふる。じゃがいもが茹だったらザルにあげる。",
     [("sprinkle", {"A:塩"}), ("parboil", {"F:じゃがいも"}), ("drain", {"U:ザル"})]),
    ("塩をふる。煮上がったら火を止める。", [("sprinkle", {"A:塩"}), ("simmer", set()), ("heat_off", set())]),
]


@pytest.mark.parametrize("text, expected", INTRANSITIVES)
def test_intransitive_verbs_of_listed_operations(text, expected):
    step = _first_step(text)
    assert [(t.operation, {f"{c.type.value}:{c.word}" for c in t.codes}) for t in step.tasks] == expected


# --------------------------------------------------------------------------
# Session 6. Scooping (すくう, すくい取る, すくい上げる) a food moves it: transfer (spec 3a rule 15, like 取り上げる);
# アクをすくう stays skim; with a hand tool before another operation it only holds the food (grips.tsv).

SCOOPING = [
    ("豚肉を穴あきお玉ですくい上げる。", [("transfer", {"F:豚肉", "T:穴あきお玉"})]),
    ("じゃがいもをすくい取って器に盛る。", [("transfer", {"F:じゃがいも"}), ("transfer", {"U:皿"})]),
    ("生地をスプーンですくって天板に落とす。", [("add", {"F:生地", "T:スプーン", "U:天板"})]),
    # negatives: the scum is skimmed, with or without a tool
    ("アクをすくい取る。", [("skim", set())]),
    ("アクが出たらすくい取る。", [("skim", set())]),
    ("アクをお玉ですくって捨てる。", [("skim", {"T:お玉"})]),
]


@pytest.mark.parametrize("sentence, expected", SCOOPING)
def test_scooping_a_food_is_transfer(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# Session 6. 蒸し焼く / 揚げ焼く (the verb forms of 蒸し焼きにする, 揚げ焼きにする) are one bake (spec 3a rule 4:
# a compound listed in section 3 is as listed), not steam then bake.

@pytest.mark.parametrize("sentence, expected", [
    ("蓋をして3分蒸し焼く。", [("cover", set()), ("bake", {"S:3分"})]),
    ("豚肉を揚げ焼く。", [("bake", {"F:豚肉"})]),
    ("豚肉を蒸す。", [("steam", {"F:豚肉"})]),  # negative: plain 蒸す stays steam
])
def test_the_verb_form_of_a_listed_compound_is_one_task(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# Session 6. Editorial lines (spec 3a rule 16): credits (写真：, 撮影：, スタイリング：) are comment; link blocks
# (関連レシピ, 〜はこちら) are reference; a name in a credit is no food (鈴木 is not 鱸).

@pytest.mark.parametrize("sentence, reason", [
    ("写真：鈴木一郎", Exclusion.COMMENT),
    ("撮影:山田", Exclusion.COMMENT),
    ("スタイリング：佐藤花子", Exclusion.COMMENT),
    ("関連レシピ：豚肉のしょうが焼き", Exclusion.REFERENCE),
    ("作り置きおかずのまとめはこちら", Exclusion.REFERENCE),
    ("豚肉を焼く。", None),
])
def test_credits_and_link_blocks(stages, sentence, reason):
    assert reason_of(stages, sentence) is reason


# --------------------------------------------------------------------------
# Session 6. A food right before ごと (what comes along with the object) or 以外 (what is left out) is no object
# (vocab/phrases/not_objects.tsv); a container before ごと stays coded.

@pytest.mark.parametrize("sentence, expected", [
    ("豚肉を漬け汁ごと加える。", [("add", {"F:豚肉"})]),
    ("キャベツを芯ごと切る。", [("cut", {"F:キャベツ"})]),
    ("にんじん以外の野菜を加える。", [("add", {"F:野菜"})]),
    ("玉ねぎ以外を鍋に入れる。", [("add", {"E:鍋"})]),
    # negatives: a container along stays, and a food with no such word is coded
    ("鍋ごと冷やす。", [("rest", {"E:鍋"})]),
    ("にんじんと玉ねぎを加える。", [("add", {"F:にんじん", "F:玉ねぎ"})]),
])
def test_a_food_that_comes_along_or_is_left_out_is_no_object(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# Session 6. A relative clause inside a sentence (spec 3a rule 12): the topic (Xは) and a を-object written before
# the clause's own を-object are the main verb's, when a main operation follows; with none they stay.

@pytest.mark.parametrize("sentence, expected", [
    ("キャベツは塩を入れた湯でさっとゆでる。",
     [("add", {"A:塩", "A:湯"}), ("parboil", {"F:キャベツ", "A:湯", "S:さっと"})]),
    ("しいたけをバターを溶かしたフライパンで焼く。",
     [("dissolve", {"A:バター", "E:フライパン"}), ("bake", {"F:しいたけ", "E:フライパン"})]),
    # negatives: the clause's own object, and a topic with no main operation after it
    ("砂糖を溶かした牛乳を注ぐ。", [("dissolve", {"A:砂糖", "F:牛乳"}), ("pour", {"F:牛乳"})]),
    ("切った玉ねぎは水にさらす。", [("cut", {"F:玉ねぎ"}), ("marinate", {"F:玉ねぎ", "A:水"})]),
])
def test_the_topic_before_a_relative_clause_is_the_main_verbs(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# Session 6. A first line without closing punctuation that ends like a heading (a verb in its dictionary form) is
# the step's title when the rest of the step is punctuated (spec 3a rule 9, as before a space), even where the
# step does not carry the verb out; a step written without punctuation keeps its first line.

def test_a_heading_line_above_punctuated_text_is_a_title():
    step = _first_step("煮る\n鍋に水と玉ねぎを入れて煮立て、豚肉を並べ入れる。")
    assert [(s.text, s.excluded) for s in step.sentences] == [
        ("煮る", Exclusion.NOT_PROCEDURE), ("鍋に水と玉ねぎを入れて煮立て、豚肉を並べ入れる。", None)]


def test_a_step_without_punctuation_keeps_its_first_line():
    step = _first_step("玉ねぎを切る\n鍋で炒める")
    assert [t.operation for t in step.tasks] == ["cut", "stir_fry"]


def test_an_unpunctuated_first_line_that_names_a_food_is_kept_unless_carried_out():
    step = _first_step("玉ねぎを切る\n鍋で豚肉を炒める。")
    assert [t.operation for t in step.tasks] == ["cut", "stir_fry"]


# --------------------------------------------------------------------------
# Session 6. Group marks in step text (spec section 2): 【A】の調味料 / (A)の材料 is still the group, as Aの調味料 is
# (group_tails.tsv); 【A】のXXX以外 is the group but the member named before 以外 (not_objects.tsv).

def _tasks_with(ingredients, step):
    text = "テスト\n[材料]\n" + "\n".join(ingredients) + "\n[作り方]\n1. " + step + "\n"
    return [(t.operation, [f"{c.type.value}:{c.word}" for c in t.codes]) for t in analyze_text(text).steps[0].tasks]


GROUPED = ("豚肉 200g", "【A】", "しょうゆ 大さじ1", "みりん 大さじ1", "だし入りみそ 大さじ2", "【B】", "砂糖 小さじ1")


@pytest.mark.parametrize("step, expected", [
    ("【A】の調味料を加える。", [("add", ["A:しょうゆ", "A:みりん", "A:だし入りみそ"])]),
    ("(A)の材料を混ぜる。", [("mix", ["A:しょうゆ", "A:みりん", "A:だし入りみそ"])]),
    ("鍋に【A】のみそ以外の材料と豚肉を入れる。", [("add", ["E:鍋", "A:しょうゆ", "A:みりん", "F:豚肉"])]),
    ("Aのみりん以外を加える。", [("add", ["A:しょうゆ", "A:だし入りみそ"])]),
    # negatives: the whole group, and a word before 以外 that names no member leaves the group whole
    ("【A】を加える。", [("add", ["A:しょうゆ", "A:みりん", "A:だし入りみそ"])]),
    ("【A】の半量を加える。", [("add", ["A:しょうゆ", "A:みりん", "A:だし入りみそ"])]),
])
def test_a_group_mark_in_step_text_names_its_members(step, expected):
    assert _tasks_with(GROUPED, step) == expected


# --------------------------------------------------------------------------
# Session 6. A brand name in katakana that UniDic splits in the step (クック|ドゥ: an adverb and a mark) still
# names the listed ingredient it begins (a short mention, not the adverb's S code).

def test_a_split_katakana_brand_name_is_the_listed_ingredient():
    assert _tasks_with(("豚肉 200g", "クックドゥ回鍋肉用 1箱"), "豚肉を炒め、クックドゥを加える。") == [
        ("stir_fry", ["F:豚肉"]), ("add", ["F:クックドゥ回鍋肉用"])]


# --------------------------------------------------------------------------
# Session 6. Remarks with no operation are comment, not no-cooking (spec section 2; comments.tsv): choosing what
# to use (〜を使ってください, as the spec's 今回は冷凍のものを使った), thanks, a chatty (笑), what happens by itself
# while the food rests (味がしみ込みます), the author's past (でした), eating. Negatives: tasting stays no-cooking
# (rule 8), and a sentence with an action keeps it.

@pytest.mark.parametrize("sentence, reason", [
    ("豚肉は脂の少ないものを使ってください。", Exclusion.COMMENT),
    ("ここでは市販のルウを使います。", Exclusion.COMMENT),
    ("いつも作ってくださる皆さん、ありがとうございます！", Exclusion.COMMENT),
    ("毎回つまみ食いしちゃってます(笑)", Exclusion.COMMENT),
    ("冷ましている間に味がしみ込みます。", Exclusion.COMMENT),
    ("子どもたちにも大好評でした♪", Exclusion.COMMENT),
    ("熱々を食べてね！", Exclusion.COMMENT),
    ("二日目の煮込んだシチューも格別なので、ぜひ楽しんでください。", Exclusion.COMMENT),  # relative clause only
    ("味をみて、濃さを確かめます。", Exclusion.NO_COOKING),
    ("豚肉を焼く(笑)", None),
    ("豚肉に塩をふって味をしみ込ませます。", None),
])
def test_remarks_with_no_operation_are_comments(stages, sentence, reason):
    assert reason_of(stages, sentence) is reason


# --------------------------------------------------------------------------
# Session 6. An adverb before する/させる names the state to reach (シャキッとさせる, しんなりさせる): it is the
# clause's predicate, not a manner of the next task (spec 3a rule 11); an adverb of an action in no table still
# moves on (rule 2b). Adverbs of degree and manner UniDic reads as na-adjectives (完全に, ぴったりと) are S (rule 7).

@pytest.mark.parametrize("sentence, expected", [
    ("キャベツは水にさらしてシャキッとさせ、水けをきる。",
     [("marinate", {"F:キャベツ", "A:水"}), ("drain", set())]),
    ("玉ねぎをしんなりさせてから皿に盛る。", [("transfer", {"U:皿"})]),
    ("ヘラでぎゅっと押しつけながら3分焼く。", [("bake", {"T:ヘラ", "S:ぎゅっと", "S:3分"})]),  # negative
    ("バターを完全に溶かす。", [("dissolve", {"A:バター", "S:完全に"})]),
    ("表面にぴったりとラップをする。", [("cover", {"S:ぴったり", "U:ラップ"})]),
])
def test_the_adverb_of_a_state_to_reach_is_no_modifier(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# Session 6. Parts of a food (food_parts.tsv): a part that qualifies another noun through の (茎の皮をむく, as
# 茎部分の皮) is no code; a part as the place on a food the task also names (さばは皮目に…) only locates; alone, or
# as an object, a part stays coded.

@pytest.mark.parametrize("sentence, expected", [
    ("しいたけは軸の先を切り落とす。", [("cut", {"F:しいたけ"})]),
    ("豚肉は皮目に切り込みを入れる。", [("cut", {"F:豚肉"})]),
    ("キャベツは茎の皮を厚めにむく。", [("peel", {"F:キャベツ", "S:厚めに"})]),
    # negatives
    ("皮目に切り込みを入れる。", [("cut", {"F:皮目"})]),
    ("軸とキャベツを炒める。", [("stir_fry", {"F:軸", "F:キャベツ"})]),
])
def test_a_part_of_a_food_is_coded_only_where_it_is_what_is_handled(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# Session 6. A division written as a noun before another operation (等分に流し入れる: pour in equal parts) is that
# operation's manner, no cut of its own; before a cut verb (4等分に切る) it is the cut's style, one task.

@pytest.mark.parametrize("sentence, expected", [
    ("生地を型に等分に流し入れる。", [("pour", {"F:生地", "U:型"})]),
    ("じゃがいもを4等分に切る。", [("cut", {"F:じゃがいも"})]),  # negative: one cut
    # 等分する directly before the operation it portions is part of it (session 9, vocab/phrases/portion_verbs.tsv:
    # gold devset 03, webstyle6 b05, webstyle7 h03, webstyle9); with another operation between it stays a cut
    # (tests/test_stage_webpages9.py)
    ("生地を4等分し、丸める。", [("shape", {"F:生地"})]),
])
def test_a_division_before_another_operation_is_its_manner(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# Session 6. A parallel construction of を-phrases, each with its own S (豚肉を3分、キャベツを1分炒める), has an
# elided verb: one task per phrase with its own S (spec 3a rule 4), the shared codes on each.

@pytest.mark.parametrize("sentence, expected", [
    ("にんじんを4分、じゃがいもを8分ほど茹でる。",
     [("parboil", {"F:にんじん", "S:4分"}), ("parboil", {"F:じゃがいも", "S:8分"})]),
    ("鍋で豚肉を3分、キャベツを1分炒める。",
     [("stir_fry", {"E:鍋", "F:豚肉", "S:3分"}), ("stir_fry", {"E:鍋", "F:キャベツ", "S:1分"})]),
    # negatives: a list of objects with one S, and phrases without an S of their own
    ("にんじんとじゃがいもを2分茹でる。", [("parboil", {"F:にんじん", "F:じゃがいも", "S:2分"})]),
    ("塩を少々、豚肉を加える。", [("add", {"A:塩", "F:豚肉"})]),
])
def test_parallel_object_phrases_with_their_own_durations(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# Session 6. Group marks as pages write them: a bare name (A, 合わせ調味料) over bulleted items (・しょうゆ 大さじ1)
# heads a group (the reader); a mark named with 印 (☆印の調味料, ★印を) is still the group (group_tails.tsv).

def test_a_bare_name_over_bulleted_items_heads_a_group():
    ingredients = ("豚肉 200g", "A", "・しょうゆ 大さじ1", "・酒 大さじ1", "B", "・砂糖 小さじ1", "・酢 大さじ1")
    assert _tasks_with(ingredients, "豚肉にAをもみ込み、Bを回しかける。") == [
        ("knead", ["F:豚肉", "A:しょうゆ", "A:酒"]), ("pour", ["A:砂糖", "A:酢"])]


def test_bulleted_items_with_no_name_over_them_are_no_group():
    assert _tasks_with(("・豚肉 200g", "・しょうゆ 大さじ1"), "豚肉にしょうゆをかける。") == [
        ("pour", ["F:豚肉", "A:しょうゆ"])]


@pytest.mark.parametrize("step, expected", [
    ("☆印の調味料を加える。", [("add", ["A:しょうゆ", "A:酒"])]),
    ("★印を回し入れる。", [("pour", ["A:砂糖", "A:酢"])]),
    ("★焦げやすいので注意。", []),  # negative: a note mark opening a remark
])
def test_a_mark_named_with_shirushi_is_the_group(step, expected):
    ingredients = ("豚肉 200g", "☆しょうゆ 大さじ1", "☆酒 大さじ1", "★砂糖 小さじ1", "★酢 大さじ1")
    assert _tasks_with(ingredients, step) == expected


def test_a_group_named_by_a_heading_word_is_no_group_as_the_adverb():
    ingredients = ("豚肉 200g", "〈仕上げ〉", "ごま 適量", "ねぎ 少々")
    assert _tasks_with(ingredients, "仕上げにごまをふる。") == [("sprinkle", ["F:ごま"])]
    assert _tasks_with(ingredients, "仕上げの材料をのせる。") == [("transfer", ["F:ごま", "F:ねぎ"])]


# --------------------------------------------------------------------------
# Session 6. Verb senses found on probes written in the style of recipe pages (spec 3a rule 15, V rows 697, 698):
# coating with flour, crumbs or batter (パン粉をつける, 衣をつける) is sprinkle, with a liquid つける stays marinate;
# 湯せんにかける is heat, not pour.

@pytest.mark.parametrize("sentence, expected", [
    ("豚肉にパン粉をつける。", [("sprinkle", {"F:豚肉", "F:パン粉"})]),
    ("チーズを湯せんにかける。", [("heat", {"F:チーズ"})]),
    # negatives
    ("豚肉を水につける。", [("marinate", {"F:豚肉", "A:水"})]),
    ("豚肉に牛乳をかける。", [("pour", {"F:豚肉", "F:牛乳"})]),
])
def test_coating_and_water_bath_senses(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# Session 6. The revised spec points, each with the spec's own examples where no test held them: section 1 (a
# sheet in the hand is T), section 3 drain (ザルにあける with U:ザル; rule 6: what is removed is not coded),
# 3a rule 4 (〜入れる compounds take the first verb), rule 7 (not S: cut shapes, quantities, sequence words,
# power), rule 12 (the head noun on both tasks), rule 14 (牛乳が冷めたら), rule 15 (休める, 取り上げる,
# 温め直す), rule 16 (〜より転載).

SPEC_EXAMPLES = [
    ("アルミホイルでごぼうの皮をこそげる。", [("peel", {"T:アルミ箔", "F:牛蒡"})]),  # section 1
    ("ラップをして冷蔵庫で冷やす。", [("cover", {"U:ラップ"}), ("rest", {"E:冷蔵庫"})]),
    ("じゃがいもをザルにあけて湯を切る。", [("drain", {"F:じゃがいも", "U:ザル"})]),  # section 3, rule 6
    ("じゃがいもをザルにあける。", [("drain", {"F:じゃがいも", "U:ザル"})]),
    ("全体にフォークで穴をあける。", []),  # negative: あける with no ザル is no drain
    ("豚肉の油を切る。", [("drain", {"F:豚肉"})]),
    ("キャベツの水気を絞る。", [("drain", {"F:キャベツ"})]),
    ("卵液を漉す。", [("drain", {"F:溶き卵"})]),
    ("豚肉を並べ入れる。", [("transfer", {"F:豚肉"})]),  # rule 4
    ("塩をふり入れる。", [("sprinkle", {"A:塩"})]),
    ("牛乳を注ぎ入れる。", [("pour", {"F:牛乳"})]),
    ("卵を割り入れる。", [("crack", {"F:卵"})]),
    ("豚肉を戻し入れる。", [("add", {"F:豚肉"})]),
    ("玉ねぎを斜めに1cm角に切る。", [("cut", {"F:玉ねぎ"})]),  # rule 7: cut shape and size are no S
    ("じゃがいもを食べやすく切る。", [("cut", {"F:じゃがいも"})]),
    ("600Wの電子レンジで2分加熱する。", [("microwave", {"E:電子レンジ", "S:2分"})]),  # power is no S
    ("一旦火を止める。", [("heat_off", set())]),
    ("水気を切ったキャベツを加える。", [("drain", {"F:キャベツ"}), ("add", {"F:キャベツ"})]),  # rule 12
    ("牛乳が冷めたら卵を加える。", [("rest", {"F:牛乳"}), ("add", {"F:卵"})]),  # rule 14
    ("生地を10分休める。", [("rest", {"F:生地", "S:10分"})]),  # rule 15
    ("豚肉を皿に取り上げる。", [("transfer", {"F:豚肉", "U:皿"})]),
    ("じゃがいもを温め直す。", [("heat", {"F:じゃがいも"})]),
]


@pytest.mark.parametrize("sentence, expected", SPEC_EXAMPLES)
def test_the_revised_spec_examples(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


def test_a_reprint_credit_is_a_comment(stages):
    assert reason_of(stages, "『家庭料理の本』より転載") is Exclusion.COMMENT  # rule 16
