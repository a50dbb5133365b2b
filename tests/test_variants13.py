"""Registers of writing that keep a step's meaning give the same tasks (session 13).

spec/motion-codes.md section 1: a word is matched on its dictionary form, so 入れる, 入れます and 入れてください are
one instruction.  Bloggers write it in dialect (入れるとよ, 水ば入れて, 混ぜたらええねん), temple columns in humble
speech (加熱いたします, でございます), handouts as an obligation (入れなければならない), and pasted chatbot answers
decorate it (**強火**で, ‼️).  Each pair below is such a way of writing and the plain form it means; the negatives
are texts that only look like one and must stay as they are.  Every sentence is written for this file.
"""

from __future__ import annotations

import importlib.util

import pytest

from kitchen_planner.analysis.pipeline import analyze_text
from kitchen_planner.analysis.registers import fold_decoration, fold_registers, register_rows
from kitchen_planner.paths import REPOSITORY_ROOT

INGREDIENTS = "豚肉 200g\n玉ねぎ 1個\n卵 2個\n塩 少々\nサラダ油 大さじ1\n砂糖 大さじ2\nしいたけ 4枚\nたれ 適量\n"


def _tasks(step: str) -> list[tuple[str, tuple[tuple[str, str], ...]]]:
    """The tasks of a one-step recipe: operation and its codes as (type, word), in order."""
    analysis = analyze_text(f"テスト\n[材料]\n{INGREDIENTS}\n[作り方]\n1. {step}\n")
    return [(task.operation, tuple((code.type.value, code.word) for code in task.codes))
            for task in analysis.steps[0].tasks]


def _excluded(step: str) -> list[str | None]:
    analysis = analyze_text(f"テスト\n[材料]\n{INGREDIENTS}\n[作り方]\n1. {step}\n")
    return [sentence.excluded.value if sentence.excluded else None for sentence in analysis.steps[0].sentences]


SAME_AS_PLAIN = [
    # 博多弁: sentence-final particles after a verb (と = のだ, とよ, ばい, ったい), ば for を after a noun
    ("豚肉ば焼いて、塩ば振るとよ。", "豚肉を焼いて、塩を振る。"),
    ("玉ねぎは薄切りにしとくと。", "玉ねぎは薄切りにしておく。"),
    ("豚肉に塩ばふっとくと。", "豚肉に塩をふっておく。"),
    ("鍋に蓋ばして、弱火で十五分煮るったい。", "鍋に蓋をして、弱火で15分煮る。"),
    ("卵は割りほぐしてから、砂糖ば加えるばい。", "卵は割りほぐしてから、砂糖を加える。"),
    ("しいたけば入れて、全体に油が回るまで炒めるとよ。", "しいたけを入れて、全体に油が回るまで炒める。"),
    # ば read by UniDic into the next word (蓋ばし as 箸) or the noun before it (み|そば), or after a step number
    # (2ば as the counter 把)
    ("落とし蓋ばし、弱火で煮る。", "落とし蓋をし、弱火で煮る。"),
    ("1と2ば鍋に加える。", "1と2を鍋に加える。"),
    ("みそば溶き入れる。", "みそを溶き入れる。"),
    # 〜ごと after a verb is 〜ように, a simile: no task of its own
    ("豚肉を焼くごと炒める。", "豚肉を焼くように炒める。"),
    # 関西弁: 〜で, 〜ねん, 〜んや after a verb; ええ for いい; 〜どく for 〜でおく
    ("玉ねぎを炒めて、塩を振るで。", "玉ねぎを炒めて、塩を振る。"),
    ("さっくり混ぜたらええねん。", "さっくり混ぜたらいい。"),
    ("ここで砂糖を加えるんや。", "ここで砂糖を加える。"),
    ("豚肉はたれに漬け込んどいて、焼く。", "豚肉はたれに漬け込んでおいて、焼く。"),
    # humble speech of a temple column
    ("豚肉を中火で加熱いたします。", "豚肉を中火で加熱します。"),
    ("玉ねぎを弱火で加熱致します。", "玉ねぎを弱火で加熱します。"),
    # the honorific お glued to a verb's 連用形 hides it from its phrase (火にかける, 水気を切る)
    ("鍋を火におかけいたします。", "鍋を火にかけます。"),
    ("豚肉は冷蔵庫で30分お漬け込みいたします。", "豚肉は冷蔵庫で30分漬け込みます。"),
    ("玉ねぎは水にさらし、水気をお切りいたします。", "玉ねぎは水にさらし、水気を切ります。"),
    # an obligation instructs the act (standard and dialect)
    ("鍋に水を入れなければなりません。", "鍋に水を入れます。"),
    ("玉ねぎは弱火で炒めないといけない。", "玉ねぎは弱火で炒める。"),
    ("塩を振らなあかん。", "塩を振る。"),
    ("アクは取らんといかん。", "アクは取る。"),
    ("豚肉は10分置かなあかん。", "豚肉は10分置く。"),   # UniDic misreads 10分置かなあかん as 分置|か|なあ|かん
    ("豚肉をよく休ませなければいけません。", "豚肉をよく休ませます。"),
    # chatbot decoration: inline bold, emoji after a sentence's end, dingbat numbers
    ("**玉ねぎ**は**薄切り**にして、**ラップ**をかける。", "玉ねぎは薄切りにして、ラップをかける。"),
    ("鍋に__サラダ油__を熱し、そのまま**粗熱**を取る。", "鍋にサラダ油を熱し、そのまま粗熱を取る。"),
    ("鍋に水を入れる‼️アクを取る。", "鍋に水を入れる。アクを取る。"),
    ("❶玉ねぎを切る。", "玉ねぎを切る。"),
    # a doubled sound word said with emphasis is the plain doubling (もっちもち: not もち, rice cake)
    ("豚肉をもっちもちになるまでこねる。", "豚肉をもちもちになるまでこねる。"),
    ("卵をふわっふわに焼く。", "卵をふわふわに焼く。"),
]


@pytest.mark.parametrize("variant, plain", SAME_AS_PLAIN)
def test_register_gives_the_plain_forms_tasks(variant, plain):
    expected = _tasks(plain)
    assert expected, f"the plain form {plain!r} gives no task: the pair tests nothing"
    assert _tasks(variant) == expected


def test_a_dialect_warning_is_excluded_as_the_standard_one():
    # あかん / いかん are だめ: a warning against overdoing, as 「混ぜすぎたらだめ！」 (excluded, rule 8)
    assert _excluded("混ぜすぎたらあかんで！") == _excluded("混ぜすぎたらだめ！")
    assert _excluded("混ぜすぎたらだめ！") == ["comment"]
    assert _excluded("玉ねぎの汁は捨てたらいかんよ。") == _excluded("玉ねぎの汁は捨てたらだめよ。")


# --------------------------------------------------------------------------
# What must stay as written

@pytest.mark.parametrize("text", [
    "鍋に入れれば煮える。",        # the conditional ば after a verb
    "時間があれば一晩置く。",      # あれば is no あれを
    "こればかりは好みで。",        # ばかり is a particle of its own
    "豚ばら肉を焼く。",            # ば inside a word
    "そばを茹でる。",
    "塩ばっかり入れない。",
    "丸ごと焼く。",                # ごと after a noun
    "混ぜるごとに色が変わる。",    # 〜ごとに: each time
    "強火で蒸さないと。",          # と after a negation: "it must be steamed"; dropping it would say the opposite
    "ここで火を止めるで、",        # で before a comma: not a sentence's end
    "手で混ぜる。",
    "ボウルで混ぜたら、よいです。",
    "たまねぎを いためると ふたを する。",  # a space between phrases is no sentence's end
    "おいしくいたします。",        # お begins the adjective, no verb
    "物足りないかんじなら塩を足す。",  # ないかん runs into 感じ
    "お好みで塩を振ります。",
    "ぎゅっぎゅっと握る。",        # one mora said twice: no emphatic doubling
    "香ばしい焼き色をつける。",    # ば inside an adjective
    "水分を飛ばす。",              # ば inside a verb
    "さいばしで混ぜる。",          # 菜箸 in kana: not さいをし|で
    "ぶたばらにくを切る。",        # 豚ばら in kana
])
def test_standard_text_is_not_folded(text):
    assert fold_registers(text) == text


@pytest.mark.parametrize("text", [
    "1) **卵液を作る**",           # a line bold as a whole: a heading
    "**ポイント**：塩を振る。",    # a bold label before a colon: a title
    "2 * 3 = 6",
])
def test_headings_and_labels_keep_their_marks(text):
    assert fold_decoration(text) == text


def test_every_register_row_folds_its_own_example():
    for row in register_rows():
        assert fold_registers(row.example) != row.example, f"registers.tsv line {row.line}: {row.example!r} unchanged"


def test_a_bad_register_row_is_a_coded_error(tmp_path, monkeypatch):
    from kitchen_planner.analysis import registers
    from kitchen_planner.errors import VocabularyError
    table = tmp_path / "registers.tsv"
    table.write_text("written\tstandard\tcontext\tregister\texample\tsource\nばい\t\tsomewhere\t博多弁\t切るばい。\tx\n",
                     encoding="utf-8")
    monkeypatch.setattr(registers, "REGISTER_TABLE", table)
    registers.register_rows.cache_clear()
    try:
        with pytest.raises(VocabularyError) as error:
            registers.register_rows()
        assert error.value.code == "E226" and error.value.line == 2
    finally:
        registers.register_rows.cache_clear()


# --------------------------------------------------------------------------
# The perturbation tool's new rewrites


def _perturb_module():
    spec = importlib.util.spec_from_file_location("perturb_corpus", REPOSITORY_ROOT / "tools" / "perturb_corpus.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_register_rewrites_are_seeded_and_keep_the_gold():
    perturb = _perturb_module()
    text = "鍋に水を入れて、豚肉を焼くように炒める。卵を加えてさっと混ぜ、ふわふわに焼きます。"
    for name in ("kansai", "hakata", "humble", "obligation", "markdown", "drawn-out", "emphatic"):
        first = perturb.transform_text(text, name, 11)
        assert first == perturb.transform_text(text, name, 11)
        assert first != text
        assert perturb.adjust_gold('[add, "F:卵"]', name, 11) == '[add, "F:卵"]'
    assert "水ば入れて" in perturb.transform_text(text, "hakata", 11)
    assert "焼くごと" in perturb.transform_text(text, "hakata", 11)
    assert perturb.registers("鶏肉を加熱します。", "humble", 11) == "鶏肉を加熱いたします。"
    assert perturb.registers("卵を混ぜる。", "obligation", 11) in ("卵を混ぜなければなりません。", "卵を混ぜないといけません。")
    assert "**鍋**" in perturb.markdown("鍋に水を入れる。", 11)


# --------------------------------------------------------------------------
# Sound words drawn out by a mark (spec 3a rule 7: an adverb of manner is S, its surface as written)

@pytest.mark.parametrize("text, operation, adverb", [
    ("豚肉をジュワ〜っと焼く。", "bake", "ジュワ〜っと"),   # ジュワ read as a noun
    ("豚肉をじゅーっと焼く。", "bake", "じゅーっと"),       # じゅ read as a symbol
    ("玉ねぎをさ〜っと茹でる。", "parboil", "さ〜っと"),     # さ〜 read as a particle
    ("塩をぱら〜っと振る。", "sprinkle", "ぱら〜っと"),
])
def test_a_drawn_out_sound_word_is_the_manner_of_its_task(text, operation, adverb):
    tasks = _tasks(text)
    assert [op for op, _ in tasks] == [operation]
    assert ("S", adverb) in tasks[0][1]


def test_a_drawn_out_particle_is_no_sound_word():
    assert all(code[0] != "S" for _, codes in _tasks("玉ねぎを〜っと鍋に入れる。") for code in codes)


def test_emoji_after_a_sentences_end_go_with_it():
    from kitchen_planner.analysis.textnorm import split_sentences
    assert split_sentences("皿に盛って完成！🎉 次はたれを作る。") == [("皿に盛って完成！🎉", True), ("次はたれを作る。", True)]
    assert split_sentences("三つ葉を散らす。👍") == [("三つ葉を散らす。👍", True)]
    # not the marks of groups and tips, not credits, not an emoji that opens the next line
    assert split_sentences("切る。★ポイント") == [("切る。", True), ("★ポイント", False)]
    assert split_sentences("焼く。© 2026 台所") == [("焼く。", True), ("© 2026 台所", False)]
    assert split_sentences("蒸す。\n⚠️やけどに注意") == [("蒸す。", True), ("⚠️やけどに注意", False)]
