"""Exclusion reasons decided by the shape of a sentence (spec section 2, 3a rule 8; session 7).

One named pattern per block, each backed by rows of vocab/phrases (remark_shapes.tsv, conditionals.tsv,
comments.tsv, references.tsv), with positive and negative cases side by side. Every sentence here was written
for these tests; the corpus (webstyle6/dev) only showed which class of sentence to look for.
"""

from __future__ import annotations

import pytest

from kitchen_planner.types import Exclusion
from sentence_cases import second_sentence, second_sentence_reason

_RECIPE = "テスト\n[材料]\n卵 2個\n塩 少々\n砂糖 大さじ1\n水 200ml\nごはん 300g\n[作り方]\n1. 鍋に水を入れる。{}\n"


def analysed(sentence: str):
    return second_sentence(_RECIPE, sentence)


def reason(sentence: str) -> Exclusion | None:
    return second_sentence_reason(_RECIPE, sentence)


# --------------------------------------------------------------------------
# A statement to the reader (remark_shapes.tsv, final): a sentence with no operation whose predicate is a noun,
# adjective, adverb or nominalised clause before a final particle or copula is a comment, not an action that is
# no cooking. An instruction of no cooking (a verb, 〜てな) stays no-cooking.

STATEMENTS = [
    ("ごはんは小さめに握るほうが食べやすいんよ。", Exclusion.COMMENT),  # 〜んよ: a nominalised clause
    ("裏返すのは、ふちが乾いてきたくらいがちょうどええ頃じゃね。", Exclusion.COMMENT),  # noun + dialect copula + ね
    ("これを田舎では「だんご汁」いうて、昔からのごちそうじゃねえ。", Exclusion.COMMENT),  # じゃねえ
    ("煮汁がとろっとするまでね♪", Exclusion.COMMENT),  # a fragment ending on a particle
    ("手を水でぬらしといてな。", Exclusion.NO_COOKING),  # negative: a request, no cooking operation
    ("指で押して、弾力があったら火が通っとるよ。", Exclusion.NO_COOKING),  # negative: a check, its verb predicate
]


@pytest.mark.parametrize("sentence, expected", STATEMENTS)
def test_a_statement_to_the_reader_is_a_comment(sentence, expected):
    assert reason(sentence) is expected


# --------------------------------------------------------------------------
# A reason (remark_shapes.tsv, reason: 〜ので, 〜から, 〜けん): with no operation the sentence is a comment;
# when every task lies in reason clauses, or the sentence ends on a reason, it explains and instructs nothing.
# A reason before an instruction keeps the instruction; 〜てから (after) is no reason.

REASONS = [
    ("鍋の取っ手は熱うなるけん、ふきんで持ってな。", Exclusion.COMMENT, 0),
    ("油がはねるから、顔を近づけないでね。", Exclusion.COMMENT, 0),
    ("皮が破れやすいきに、そっと扱うてな。", Exclusion.COMMENT, 0),
    ("冷めたら固うなるけん、急いでな。", Exclusion.COMMENT, 0),  # the rest task of 冷めたら lies in the reason
    ("先に卵を入れたら固まってしまうけんね。", Exclusion.COMMENT, 0),  # ends on a reason
    ("焦げやすいけん、弱火で焼いてな。", None, 1),  # negative: the instruction after the reason is kept
    ("味がしみるまで、ことこと20分ほど煮るけん。", None, 1),  # negative: ends on a reason whose verb is the task
    ("砂糖を炒めてから塩を加える。", None, 2),  # negative: 〜てから is a case particle, not a reason
]


@pytest.mark.parametrize("sentence, expected, tasks", REASONS)
def test_a_reason_with_no_instruction_is_a_comment(sentence, expected, tasks):
    result = analysed(sentence)
    assert result.excluded is expected
    if expected is None:
        assert len(result.tasks) == tasks


# --------------------------------------------------------------------------
# Advice on doing an act (remark_shapes.tsv, advice: 〜するときは, 〜する際は): a sentence with no operation framed
# by an act is a comment, not an option hanging on a judgement; a frame that is a state (〜が小さいときは) stays
# conditional.

ADVICE_FRAMES = [
    ("卵を割るときは、平らなところに打ちつけるようにしてな。", Exclusion.COMMENT),
    ("ごはんを握る際は、手のひらで包むようにするときれいに仕上がります。", Exclusion.COMMENT),
    ("鍋が小さいときは、2回に分けてな。", Exclusion.CONDITIONAL),  # negative: a state, judged
]


@pytest.mark.parametrize("sentence, expected", ADVICE_FRAMES)
def test_advice_framed_by_an_act_is_a_comment(sentence, expected):
    assert reason(sentence) is expected


# --------------------------------------------------------------------------
# Tasting on its own (remark_shapes.tsv, tasting; spec 3a rule 8) is no-cooking, also when written as a bare noun;
# tasting inside a sentence with an action keeps the action.

TASTING = [
    ("最後にもう一度味見を♪", Exclusion.NO_COOKING, 0),  # a bare noun: no verb at all
    ("スープの味を確かめてね。", Exclusion.NO_COOKING, 0),
    ("味をみて、塩で味を調える。", None, 1),  # negative: season is kept
    ("塩の量は味をみながら加減するとよいでしょう。", Exclusion.COMMENT, 0),  # negative: a remark stays a comment
]


@pytest.mark.parametrize("sentence, expected, tasks", TASTING)
def test_tasting_on_its_own_is_no_cooking(sentence, expected, tasks):
    result = analysed(sentence)
    assert result.excluded is expected
    assert len(result.tasks) == tasks if expected is None else True


# --------------------------------------------------------------------------
# An alternative for a cook who lacks a tool or food (conditionals.tsv: 〜がない人は, 〜がなかったら, as 〜ない方は
# and 〜なければ): the sentence's only actions hang on the condition. なくなったら (has run out) is a temporal
# clause, not a condition.

LACKING = [
    ("蒸し器がない人は、鍋に湯を張って蒸す。", Exclusion.CONDITIONAL),
    ("すりこぎがなかったら、ボウルの底でつぶす。", Exclusion.CONDITIONAL),
    ("辛いのが苦手な人は、塩を減らして煮てな。", Exclusion.CONDITIONAL),
    ("水分がなくなったら火を止める。", None),  # negative: temporal
]


@pytest.mark.parametrize("sentence, expected", LACKING)
def test_an_alternative_for_a_missing_tool_is_conditional(sentence, expected):
    assert reason(sentence) is expected


# --------------------------------------------------------------------------
# Dialect remarks (comments.tsv, decisive: 〜んでええ, 〜てもええ, 〜とええ, as 〜てもいい and 〜といい): the
# sentence is a remark even where it names an operation; the instruction form 〜といてな keeps its task.

DIALECT_REMARKS = [
    ("ここは混ぜんでええよ。", Exclusion.COMMENT),
    ("ラップをかけといたら、乾かんでええよ。", Exclusion.COMMENT),
    # session 12: a permitted operation (〜てもええ, 〜てもいい) is optional, conditional (remark_shapes.tsv
    # permission; gold in webstyle6, 8, 9, 10 and 11), no longer a remark
    ("仕上げに塩をふってもええよ。", Exclusion.CONDITIONAL),
    ("ラップをかけといてな。", None),  # negative: an instruction
]


@pytest.mark.parametrize("sentence, expected", DIALECT_REMARKS)
def test_dialect_remarks_are_comments(sentence, expected):
    assert reason(sentence) is expected


# --------------------------------------------------------------------------
# Another recipe named by its title in brackets (references.tsv: レシピ「…」, spec 3a rule 16) is a reference.

REFERENCES = [
    ("たれのアレンジは、レシピ「ねぎ塩だれ」もどうぞ。", Exclusion.REFERENCE),
    ("「おいしくなあれ」と声をかける。", Exclusion.COMMENT),  # negative: a quote, no recipe named
]


@pytest.mark.parametrize("sentence, expected", REFERENCES)
def test_a_recipe_named_in_brackets_is_a_reference(sentence, expected):
    assert reason(sentence) is expected


# --------------------------------------------------------------------------
# A shortage or a risk that may arise while cooking, with its remedy (conditionals.tsv: 〜が少なくなったら,
# 〜が減ったら, 〜が足りなくなったら, 〜そうになったら): the action hangs on what the cook sees, so the sentence is
# conditional; in a ※ note too. Until-clauses (少なくなるまで) and state clauses of the procedure stay tasks.

SHORTAGES = [
    ("煮ている間に湯が少なくなったら、熱湯を足す。", Exclusion.CONDITIONAL),
    ("※途中で煮汁が減ってきたら、水を少し加えてください。", Exclusion.CONDITIONAL),
    ("焼いている間に油が足りなくなったら、少し足してな。", Exclusion.CONDITIONAL),
    ("焦げそうになったら、水を大さじ1加える。", Exclusion.CONDITIONAL),
    ("煮汁が少なくなるまで煮る。", None),  # negative: until
    ("色が変わったら水を加える。", None),  # negative: a state clause of the procedure (spec section 2)
]


@pytest.mark.parametrize("sentence, expected", SHORTAGES)
def test_a_remedy_for_a_shortage_is_conditional(sentence, expected):
    assert reason(sentence) is expected


# --------------------------------------------------------------------------
# A description of what happens (exclusions.py: the last clause's verb has a subject marked が and no を-object,
# and no action comes before it): a sentence with no operation is a comment, not an instruction of no cooking.
# An instruction with an object (濃さを確かめる-like) and a check after an action (指で押して、…) stay no-cooking.

DESCRIPTIONS = [
    ("このひと手間で、仕上がりがまるで違います。", Exclusion.COMMENT),
    ("ここでだいたいの味が決まります。", Exclusion.COMMENT),
    ("しばらくすると、甘い香りが漂ってきます♪", Exclusion.COMMENT),
    ("使った道具を片付けておく。", Exclusion.NO_COOKING),  # negative: an object, an instruction of no cooking
    ("竹串で刺して、透き通った汁が出てきたら大丈夫。", Exclusion.COMMENT),  # 大丈夫: an evaluation (comments.tsv)
]


@pytest.mark.parametrize("sentence, expected", DESCRIPTIONS)
def test_a_description_of_what_happens_is_a_comment(sentence, expected):
    assert reason(sentence) is expected


# --------------------------------------------------------------------------
# Tips lines (tips.tsv): a label as the topic (ポイントは、…こと) or in brackets (【ポイント】…, text right after the
# bracket) makes the line a comment even where it names operations; a tip word inside an instruction does not.

TIPS_LINES = [
    ("ポイントは、強火で手早く炒めること。", Exclusion.COMMENT),
    ("【ポイント】卵は常温に戻してから溶いてください。", Exclusion.COMMENT),
    ("【コツ】焼く前に生地を30分休ませる。", Exclusion.COMMENT),
    ("ポイントを押さえて、卵を溶いて加える。", None),  # negative: no label
]


@pytest.mark.parametrize("sentence, expected", TIPS_LINES)
def test_tips_lines_under_a_label_are_comments(sentence, expected):
    assert reason(sentence) is expected


# --------------------------------------------------------------------------
# Storage notes (comments.tsv, decisive: 〜もちます, 〜日持ちします) are comments even where they name an
# operation; a pointer to another article (references.tsv: 記事) is a reference.

STORAGE_AND_POINTERS = [
    ("保存容器に入れて、冷蔵で3日ほどもちます。", Exclusion.COMMENT),
    ("瓶に詰めておけば、冷蔵庫で2週間日持ちします。", Exclusion.COMMENT),
    ("ゆで卵の作り方は、以前の記事で紹介しています。", Exclusion.REFERENCE),
    ("保存容器に入れて冷蔵庫で冷やす。", None),  # negative: an instruction
]


@pytest.mark.parametrize("sentence, expected", STORAGE_AND_POINTERS)
def test_storage_notes_and_pointers_to_articles(sentence, expected):
    assert reason(sentence) is expected


# --------------------------------------------------------------------------
# The author's account and warnings (exclusions.py; remark_shapes.tsv, warning; comments.tsv, ending): a sentence
# with no operation in the past tense (〜た, dialect 〜よった) or with a negative purpose (〜ないように, 〜んように)
# is a comment; so are 〜てもかまわない/〜かまわん and what the dish goes with (〜に合います). An instruction of no
# cooking in the present stays no-cooking; a negative purpose before an operation keeps the operation.

ACCOUNTS_AND_WARNINGS = [
    ("昔は正月になると、どこの家でもよう作りよった。", Exclusion.COMMENT, 0),
    ("初めて作った日は、家族みんなで取り合いになった。", Exclusion.COMMENT, 0),
    ("鍋底が焦げつかんように、ときどき鍋をゆすってやってな。", Exclusion.COMMENT, 0),
    ("形はそろわんでもかまわんよ。", Exclusion.COMMENT, 0),
    ("パンにもご飯にもよく合います。", Exclusion.COMMENT, 0),
    ("使った道具を片付けておく。", Exclusion.NO_COOKING, 0),  # negative: present, an instruction
    ("焦げないように、弱火で混ぜる。", None, 1),  # negative: the operation is kept
]


@pytest.mark.parametrize("sentence, expected, tasks", ACCOUNTS_AND_WARNINGS)
def test_accounts_and_warnings_are_comments(sentence, expected, tasks):
    result = analysed(sentence)
    assert result.excluded is expected
    assert len(result.tasks) == tasks


# --------------------------------------------------------------------------
# Page furniture: an announcement of the next post (comments.tsv: 次回, 〜を紹介します) is a comment; a related-recipe
# line (references.tsv: 関連：) is a reference.

PAGE_LINES = [
    ("次回は、このたれを使ったアレンジを紹介します。", Exclusion.COMMENT),
    ("関連：豚こま肉のしょうが焼き", Exclusion.REFERENCE),
    ("関連する話は、また別の機会に。", Exclusion.COMMENT),  # negative: no related-recipe label, a remark
]


@pytest.mark.parametrize("sentence, expected", PAGE_LINES)
def test_page_lines(sentence, expected):
    assert reason(sentence) is expected


# --------------------------------------------------------------------------
# How a result varies (comments.tsv, decisive: 〜によって異なります/違います): a remark even where a noun of the
# sentence names an operation (焼き時間); an instruction that depends on the appliance is kept.

VARIES = [
    ("トースターの機種によって焼き時間は異なります。", Exclusion.COMMENT),
    ("煮る時間は鍋の厚さによって違います。", Exclusion.COMMENT),
    ("トースターで5分焼く。", None),  # negative
]


@pytest.mark.parametrize("sentence, expected", VARIES)
def test_how_a_result_varies_is_a_comment(sentence, expected):
    assert reason(sentence) is expected


# --------------------------------------------------------------------------
# An alternative remarked on (remark_shapes.tsv, concession: 〜ても/〜でも after a verb): when every task lies
# before the concession and the main clause says what results, the sentence is a comment; an operation after
# the concession is an instruction and keeps the sentence.

CONCESSIONS = [
    ("ラップを広げて、その上で包んでも形がきれいにまとまるよ。", Exclusion.COMMENT, 0),
    ("鍋に入れて煮込んでも、形は崩れません。", Exclusion.COMMENT, 0),
    ("よく混ぜても粉っぽさが残るときは、水を少し加える。", Exclusion.CONDITIONAL, 0),  # negative: an action after
    ("冷めても固くならないように、片栗粉を加える。", None, 2),  # negative: the task after the concession is kept
]


@pytest.mark.parametrize("sentence, expected, tasks", CONCESSIONS)
def test_an_alternative_remarked_on_is_a_comment(sentence, expected, tasks):
    result = analysed(sentence)
    assert result.excluded is expected
    assert len(result.tasks) == tasks if expected is None else True


# --------------------------------------------------------------------------
# 〜なら is a condition only as the copula's conditional (甘めが好きなら); the verb なる in 〜ならないように is no
# condition (sequencing._conditional_marker), so the operation after it is an instruction.

NARU_IS_NO_CONDITION = [
    ("固くならないように、弱火で混ぜる。", None),
    ("だまにならないよう、少しずつ加える。", None),
    ("甘めが好きなら、砂糖を足す。", Exclusion.CONDITIONAL),  # negative: the conditional なら
]


@pytest.mark.parametrize("sentence, expected", NARU_IS_NO_CONDITION)
def test_the_verb_naru_is_no_condition(sentence, expected):
    assert reason(sentence) is expected


# --------------------------------------------------------------------------
# Casual asides (comments.tsv, ending: 笑, w, (^^), 〜になる, 〜だけ): a sentence with no operation that ends in
# laughter, an emoticon, what the dish becomes or "all that is left" is a comment; with an operation it is kept.

CASUAL_ASIDES = [
    ("ついつい食べすぎちゃう笑", Exclusion.COMMENT),
    ("気づいたら半分なくなってたw", Exclusion.COMMENT),
    ("とっても簡単です(^^)", Exclusion.COMMENT),
    ("生地はふわっふわになるよ〜♪", Exclusion.COMMENT),
    ("あとはみんなで食べるだけ♪", Exclusion.COMMENT),
    ("あとは180℃のオーブンで20分焼くだけ！", None),  # negative: an operation
]


@pytest.mark.parametrize("sentence, expected", CASUAL_ASIDES)
def test_casual_asides_are_comments(sentence, expected):
    assert reason(sentence) is expected


# --------------------------------------------------------------------------
# 〜場合がある/〜場合もある (there are cases where; conditionals.tsv, none) remarks on a risk and puts no condition on
# the action after it; 〜場合は is the condition.

CASES_WHERE = [
    ("弱火でも焦げる場合があるので、様子を見ながら焼く。", None),
    ("鍋によっては吹きこぼれる場合もあるので、蓋をずらして煮る。", None),
    ("焦げそうな場合は、弱火にして焼く。", Exclusion.CONDITIONAL),  # negative: 〜場合は
]


@pytest.mark.parametrize("sentence, expected", CASES_WHERE)
def test_there_are_cases_where_is_no_condition(sentence, expected):
    assert reason(sentence) is expected


# --------------------------------------------------------------------------
# Cleaning up (remark_shapes.tsv, cleanup): washing or tidying the cook's hands and tools, with no food among the
# tasks' codes, is no-cooking; washing a food in the same sentence keeps it.

CLEANING_UP = [
    ("使い終わった道具は、すぐに洗っておこう。", Exclusion.NO_COOKING),
    ("始める前に、手をよく洗ってください。", Exclusion.NO_COOKING),
    ("洗った鍋は拭いて片付けておく。", Exclusion.NO_COOKING),
    ("手を洗って、米を研ぐ。", None),  # negative: a food is washed
    ("鍋をさっと洗って、再び火にかける。", None),  # negative: no cleanup word, the pan is used again
]


@pytest.mark.parametrize("sentence, expected", CLEANING_UP)
def test_cleaning_up_is_no_cooking(sentence, expected):
    assert reason(sentence) is expected


# --------------------------------------------------------------------------
# A maker recommending its product (comments.tsv, ending: 〜をお使いください, 〜をご使用ください): choosing what to use
# is no operation (spec section 2: 今回は冷凍のものを使った is a comment); an instruction that uses it is kept.

PRODUCT_CHOICE = [
    ("酢は「まろやか米酢」をお使いください。", Exclusion.COMMENT),
    ("ゼラチンは顆粒タイプをご使用ください。", Exclusion.COMMENT),
    ("鍋に米酢と砂糖を入れて混ぜる。", None),  # negative
]


@pytest.mark.parametrize("sentence, expected", PRODUCT_CHOICE)
def test_a_product_recommendation_is_a_comment(sentence, expected):
    assert reason(sentence) is expected


# --------------------------------------------------------------------------
# Reader comments and replies (remark_shapes.tsv, reader: コメント：, つくれぽ, お返事：) are comments, also where they
# name a recipe or a page; a pointer to another post of the blog (references.tsv: 前に書いた, 以前紹介した) is a
# reference.

READERS_AND_POSTS = [
    ("コメント：いつもレシピを参考にしています♪", Exclusion.COMMENT),
    ("お返事：記事を読んでもらえて嬉しいです。", Exclusion.COMMENT),
    ("前に書いた「だしのとり方」も見てみてね。", Exclusion.REFERENCE),
    ("焼き方は前回のレシピを参考にしてください。", Exclusion.REFERENCE),  # negative: no reader label
]


@pytest.mark.parametrize("sentence, expected", READERS_AND_POSTS)
def test_reader_comments_and_pointers_to_posts(sentence, expected):
    assert reason(sentence) is expected
