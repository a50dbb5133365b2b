"""Ways of writing Japanese recipes that keep a step's meaning give the same tasks (session 12).

spec/motion-codes.md section 1: a word is matched on its dictionary form and script variants are one word; 3a
rule 7: quantities and sizes are no S code; 3a rule 2a: a clause restating the operation just instructed is no
task of its own.  Each pair below is a way of writing met on real pages (children's recipes written in hiragana
with spaces between phrases, cookbooks of before 1946 with the old kana spelling and old units, pages that drop
okurigana) and the plain form it means; the negatives are texts that only look like one and must stay as they are.
Every sentence is written for this file.
"""

from __future__ import annotations

import pytest

from kitchen_planner.analysis.morphology import without_okurigana
from kitchen_planner.analysis.pipeline import analyze_text
from kitchen_planner.analysis.variants import fold_historical_kana, normalise_step

INGREDIENTS = "豚肉 200g\n玉ねぎ 1個\n卵 2個\n塩 少々\nサラダ油 大さじ1\nさとう 大さじ2\nバター 20g\nだいこん 1/4本\n酒 大さじ1\n"


def _tasks(step: str) -> list[tuple[str, tuple[tuple[str, str], ...]]]:
    """The tasks of a one-step recipe: operation and its codes as (type, word), in order."""
    analysis = analyze_text(f"テスト\n[材料]\n{INGREDIENTS}\n[作り方]\n1. {step}\n")
    return [(task.operation, tuple((code.type.value, code.word) for code in task.codes))
            for task in analysis.steps[0].tasks]


def _operations(step: str) -> list[str]:
    return [operation for operation, _ in _tasks(step)]


SAME_AS_PLAIN = [
    # hiragana with a space between phrases: a phrase UniDic would start with a particle (や|き, や|すま) is
    # read on its own; hiragana units after a digit
    ("オーブンで 15ふん やきます。", "オーブンで15分焼きます。"),
    ("れいぞうこで 1じかん やすませます。", "冷蔵庫で1時間休ませます。"),
    ("さとうを 3かいに わけて くわえます。", "砂糖を3回に分けて加えます。"),
    ("ふたを して、よわびで 8ぷん にます。", "ふたをして、弱火で8分煮ます。"),
    # cookware in hiragana by its reading, fused with the particle after it (お|さらに, て|ん|ぱん)
    ("やいた ぶたにくを おさらに とりだす。", "焼いた豚肉をお皿に取り出す。"),
    ("てんぱんに クッキングシートを しいて、たまねぎを ならべる。", "天板にクッキングシートを敷いて、玉ねぎを並べる。"),
    # the old kana spelling (歴史的仮名遣い) and iteration marks
    ("玉ねぎはよく洗ひ、薄く切つて置く。", "玉ねぎはよく洗い、薄く切って置く。"),
    ("塩にて味を調へる。", "塩で味を調える。"),
    ("玉ねぎと豚肉を炒め合はせる。", "玉ねぎと豚肉を炒め合わせる。"),
    ("豚肉をさつと茹でる。", "豚肉をさっと茹でる。"),
    ("形を整へて皿に盛る。", "形を整えて皿に盛る。"),
    ("卵をくゞらせる。", "卵をくぐらせる。"),
    ("玉ねぎが煮詰まつたら火を止める。", "玉ねぎが煮詰まったら火を止める。"),
    # okurigana left out of a compound (卵焼き鍋 / 卵焼鍋)
    ("卵焼鍋にサラダ油をひく。", "卵焼き鍋にサラダ油をひく。"),
    # old length units and fractions are sizes and amounts, not durations (rule 7)
    ("玉ねぎは一寸五分位に切る。", "玉ねぎは4cm位に切る。"),
    ("豚肉は二寸角に切る。", "豚肉は6cm角に切る。"),
    ("卵の3分の1を流し入れる。", "卵を流し入れる。"),
    ("卵の三分の一を流し入れる。", "卵を流し入れる。"),
    # 〜かける after a verb is "about to" (rule 2b: a state clause), not the pour of ソースをかける
    ("豚肉の色が変わりかけたら裏返す。", "豚肉の色が変わったら裏返す。"),
    ("豚肉の色の変りかけた所で裏返す。", "豚肉の色が変わったら裏返す。"),
    # compound verbs written in hiragana (まわし|いれる, わりい|れる as UniDic splits them)
    ("しょうゆをまわしいれる。", "醤油を回し入れる。"),
    ("ボウルにたまごをわりいれて、まぜる。", "ボウルに卵を割り入れて、混ぜる。"),
    ("たまねぎをながしいれます。", "玉ねぎを流し入れます。"),
    # 煮 written in kana at the start of a clause, where UniDic reads a particle に
    ("みずをいれ、にたったらたまねぎをいれる。", "水を入れ、煮立ったら玉ねぎを入れる。"),
    ("よわびで20ぷんほどにます。", "弱火で20分ほど煮ます。"),
    ("たまねぎを3分にる。", "玉ねぎを3分煮る。"),
    # row conditions and phrase tables read in hiragana too: へた/たね as the objects of a trim, ふたたび no S
    ("たまねぎはへたとたねをとる。", "玉ねぎはヘタと種を取る。"),
    ("ふたたびたまねぎをいためる。", "再び玉ねぎを炒める。"),
    # a particle before a listed ingredient is not the start of another word's reading (に|たまご, not 煮卵)
    ("ボウルにたまごをいれる。", "ボウルに卵を入れる。"),
    # an adverb written inside a multi-word operation (火を弱める): the operation, the adverb its S
    ("火をぐっと弱めて、玉ねぎを炒める。", "ぐっと火を弱めて、玉ねぎを炒める。"),
    # the idiom 水気を切る in hiragana, in its て-form, with an adverb inside (みず|け|を|よく|きっ|て)
    ("たまねぎはみずけをよくきって、ボウルにいれる。", "玉ねぎは水気をよく切って、ボウルに入れる。"),
    # a reading that would swallow the particle after a word (みずに: 水 + に, not 水煮)
    ("たまねぎをみずにさらす。", "玉ねぎを水にさらす。"),
    # a listed ingredient written in hiragana is the listed one (さけ: the 酒 of the list, not 鮭)
    ("ぶたにくにさけをふる。", "豚肉に酒をふる。"),
    # a sound word closed by っと that UniDic splits off as the particle と
    ("ぶたにくを ぎゅっぎゅっと にぎる。", "豚肉をぎゅっぎゅっと握る。"),
    # the quoted name of an appliance's key is no verb (「まぜる」キー)
    ("「まぜる」キーを押して5分加熱する。", "5分加熱する。"),
    # rule 15: ふたを閉める is 蓋をする in the same sense
    ("鍋のふたを閉めて5分煮る。", "鍋に蓋をして5分煮る。"),
]


@pytest.mark.parametrize("variant, plain", SAME_AS_PLAIN)
def test_variant_gives_the_plain_forms_tasks(variant, plain):
    expected = _tasks(plain)
    assert expected, f"the plain form {plain!r} gives no task: the pair tests nothing"
    assert _tasks(variant) == expected


# --------------------------------------------------------------------------
# What must stay as written

@pytest.mark.parametrize("text", [
    "鍋へ入れる",        # へ is the particle: 鍋え reads no word
    "肉は焼く",          # は after a kanji is the topic particle
    "まつたけを焼く",    # a word spelled through the つ
    "湯が立つ",          # 立つ is a verb as written
    "一つずつ",
])
def test_modern_spellings_are_not_respelled(text):
    assert fold_historical_kana(text) == text


def test_historical_kana_respelled():
    assert fold_historical_kana("よく洗ひ、たつぷりの水に浸す") == "よく洗い、たっぷりの水に浸す"
    assert fold_historical_kana("火をやゝ弱める") == "火をやや弱める"


def test_issun_is_a_length_only_before_a_size_word():
    assert normalise_step("一寸焼く") == "一寸焼く"  # ちょっと: a little
    assert normalise_step("一寸角に切る") == "1寸角に切る"


def test_okurigana_left_out_of_a_compound():
    assert without_okurigana("卵焼き鍋") == "卵焼鍋"
    assert without_okurigana("干し椎茸") == "干椎茸"
    assert without_okurigana("鍋に油") == ""  # に is a particle: two words
    assert without_okurigana("玉ねぎ") == ""


def test_kana_ni_stays_a_particle_where_no_verb_of_ni_follows():
    assert normalise_step("10分にする") == "10分にする"  # 煮|する is no verb form
    assert normalise_step("5分ごとにまぜる") == "5分ごとにまぜる"
    assert normalise_step("これくらいになると") == "これくらいになると"
    assert normalise_step("、にんじんを切る") == "、にんじんを切る"


def test_a_tool_spelling_before_kara_is_a_place():
    # はしから巻く: from the edge (端), not with chopsticks (箸)
    assert _tasks("たまごを はしから まきます。") == [("wrap", (("F", "卵"),))]
    assert ("T", "菜箸") in _tasks("菜箸で卵を混ぜる。")[0][1]


def test_a_pour_still_pours():
    assert _operations("豚肉にソースをかける。") == ["pour"]
    assert _operations("豚肉にサラダ油を回しかける。") == ["pour"]


def test_a_duration_before_mae_ni_is_a_point_in_time():
    # 2時間前に出す: two hours before (when), not for two hours (how long): no S (rule 7)
    assert _tasks("バターは2時間前に冷蔵庫から出す。") == _tasks("バターは冷蔵庫から出す。")
    assert ("S", "2時間") in _tasks("冷蔵庫で2時間休ませる。")[0][1]


@pytest.mark.parametrize("text", [
    "表面にぷつぷつと泡が出る",  # a doubled sound word
    "時間がたつと沈む",          # the verb 経つ before the conditional と
    "いつか作りたい",
])
def test_modern_tsu_stays(text):
    assert fold_historical_kana(text) == text


def test_compounds_of_their_own_meaning_give_no_task():
    # 切り替える (switch a mode) and 取り付ける (fit a part) are words of their own, not cut or transfer (rule 15)
    assert _operations("バターが溶けたら保温に切り替える。") == ["dissolve"]
    assert _operations("パドルを本体に取り付け、バターを入れる。") == ["add"]
