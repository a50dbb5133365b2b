"""Stage-level table tests: a small input and the table it must give, for extraction, sequencing and
exclusion (issue 8 item 9), positive and negative cases side by side.

Every sentence here was written for these tests in the style of real recipe pages; none is taken from
the development corpora.  Each stage is run on its own: extraction's codes, sequencing's tasks,
exclusion's reason.
"""

from __future__ import annotations

import pytest

from kitchen_planner.analysis.extraction import Extractor
from kitchen_planner.analysis.pipeline import analyze_text, load_default_vocabulary
from kitchen_planner.analysis.reader import parse_recipe_text
from kitchen_planner.analysis.sequencing import Sequencer, decide_exclusion
from kitchen_planner.types import CodeType, Exclusion

INGREDIENTS = ("豚肉 200g", "玉ねぎ 1個", "にんじん 1本", "じゃがいも 2個", "卵 2個", "牛乳 200ml", "チーズ 30g",
               "バター 10g", "塩 少々", "油 大さじ1", "キャベツ 1/4個", "しいたけ 4枚", "生地 1枚")


@pytest.fixture(scope="module")
def stages():
    vocabulary = load_default_vocabulary()
    text = "テスト\n[ingredients]\n" + "\n".join(INGREDIENTS) + "\n[steps]\n" + \
        "\n".join(f"{n}. 下ごしらえをする。" for n in range(1, 6)) + "\n"
    recipe = parse_recipe_text(text, "<stage tables>")
    return Extractor(vocabulary, recipe), Sequencer(vocabulary)


def codes_of(stages, sentence: str, *types: CodeType) -> list[tuple[str, str]]:
    extractor, _ = stages
    found = extractor.extract(sentence)
    return [(m.code.type.value, m.code.word) for m in found.matches if not types or m.code.type in types]


def tasks_of(stages, sentence: str) -> list[tuple[str, set[str]]]:
    extractor, sequencer = stages
    result = sequencer.sequence(extractor.extract(sentence))
    return [(t.operation, {f"{c.type.value}:{c.word}" + (f"@{c.ref}" if c.ref and c.word[0] != "@" else "")
                           for c in t.codes})
            for t in result.tasks]


def reason_of(stages, sentence: str) -> Exclusion | None:
    extractor, sequencer = stages
    codes = extractor.extract(sentence)
    return decide_exclusion(codes.text, sequencer.sequence(codes)).reason


# --------------------------------------------------------------------------
# Extraction: S codes (spec 3a rule 7; issue 8 item 6)

S_CODES = [
    ("約3分煮る。", ["3分"]),  # 約 is an approximation, not a quantity
    ("10分程煮る。", ["10分"]),
    ("5分ほど置く。", ["5分"]),
    ("1分半焼く。", ["1分半"]),
    ("電子レンジで1分30秒加熱する。", ["1分30秒"]),  # a compound duration is one S (webstyle4 dev h07 step 4)
    ("1時間30分煮込む。", ["1時間30分"]),
    ("一晩置く。", ["一晩"]),
    ("しばらく置く。", ["しばらく"]),
    ("ぎゅっと絞る。", ["ぎゅっと"]),  # adverbs UniDic tags as adverbs are S
    ("うっすら焼き色をつける。", ["うっすら"]),
    ("ぐるぐる混ぜる。", ["ぐるぐる"]),
    ("ムラなく混ぜる。", ["ムラなく"]),
    ("綺麗に並べる。", ["綺麗に"]),
    # negatives: sequence words, quantities and attitude words are no S
    ("まず玉ねぎを切る。", []),
    ("再び火にかける。", []),
    ("さらに炒める。", []),
    ("たっぷりの湯で茹でる。", []),
    ("少し水を足す。", []),
    ("なるべく弱火で焼く。", []),
    ("大さじ1の油をひく。", []),
]


@pytest.mark.parametrize("sentence, expected", S_CODES)
def test_s_codes(stages, sentence, expected):
    assert [word for _, word in codes_of(stages, sentence, CodeType.S)] == expected


# Extraction: verbs as real recipes write them (issue 8 item 3; spec 3a rule 4)

VERB_OPERATIONS = [
    ("卵を割りほぐす。", ["crack"]),  # compound: the first verb's operation
    ("生地を練り混ぜる。", ["knead"]),
    ("しいたけの軸を切り落とす。", ["cut"]),
    ("じゃがいもを洗い流す。", ["wash"]),
    ("じゃがいもをスライスする。", ["cut"]),  # noun + する
    ("キャベツを水洗いする。", ["wash"]),
    ("豚肉は油切りをする。", ["drain"]),
    ("じゃがいもは拍子木切りにする。", ["cut"]),  # every 〜切りにする
    ("にんじんは短冊切りにする。", ["cut"]),
    ("しいたけに切り込みを入れる。", ["cut"]),  # idioms whose noun changes the operation
    ("ラップをかける。", ["cover"]),
    ("蓋を外す。", ["cover"]),
    ("電子レンジにかける。", ["microwave"]),
    ("ザルにあげる。", ["drain"]),
    # negatives: sequence verbs and state verbs give no operation
    ("続いて玉ねぎを用意する。", []),
    ("色が変わる。", []),
]


@pytest.mark.parametrize("sentence, expected", VERB_OPERATIONS)
def test_verb_operations(stages, sentence, expected):
    assert [operation for operation, _ in tasks_of(stages, sentence)] == expected


def test_a_reference_in_lenticular_brackets_is_a_step_reference(stages):
    extractor, _ = stages
    refs = [m.code.ref for m in extractor.extract("【2】の豚肉を取り分ける。").matches if m.code.ref]
    assert refs == [2]


def test_lenticular_brackets_with_a_word_stay_an_aside(stages):
    assert codes_of(stages, "【ポイント】豚肉を焼く。", CodeType.F) == [("F", "豚肉")]


# --------------------------------------------------------------------------
# Sequencing: tasks per sentence

SEQUENCING = [
    # rule 14: intransitive temporal clauses of listed operations are tasks and code their subject
    ("チーズが溶けたら火を止める。", [("dissolve", {"F:チーズ"}), ("heat_off", set())]),
    ("じゃがいもが煮えたら器に盛る。", [("simmer", {"F:じゃがいも"}), ("transfer", {"U:皿"})]),
    ("味がなじんだら器に盛る。", [("rest", set()), ("transfer", {"U:皿"})]),
    # rule 2b: state clauses are not
    ("色が変わったら火を止める。", [("heat_off", set())]),
    ("火が通ったら器に盛る。", [("transfer", {"U:皿"})]),
    # issue 8 item 4: an object survives a state clause between it and its verb
    ("2を色が変わるまで炒める。", [("stir_fry", {"F:@2"})]),
    ("【2】の豚肉を冷めないうちに取り分ける。", [("transfer", {"F:豚肉@2"})]),
    # ... but not a clause of its own operation
    ("豚肉を焼く前に塩をふる。", [("sprinkle", {"A:塩"})]),
    ("玉ねぎを入れずに炒める。", [("stir_fry", set())]),
    # rule 4: compounds give one task
    ("卵を割りほぐす。", [("crack", {"F:卵"})]),
    ("アクをすくい取る。", [("skim", set())]),
    # rule 11: 置く with a duration is rest, with a place transfer
    ("しばらく置く。", [("rest", {"S:しばらく"})]),
    ("約10分置く。", [("rest", {"S:10分"})]),
    ("皿に置く。", [("transfer", {"U:皿"})]),
    # section 1: sheets and cloths by use
    ("キッチンペーパーで水気を拭き取る。", [("wipe", {"T:キッチンペーパー"})]),
    ("ラップで包む。", [("wrap", {"U:ラップ"})]),
    ("ふきんをかけて休ませる。", [("cover", {"U:ふきん"}), ("rest", set())]),
    ("ぬれぶきんの上にフライパンを置く。", [("transfer", {"T:ぬれぶきん", "E:フライパン"})]),
    ("バットにキッチンペーパーを敷く。", [("transfer", {"U:バット", "T:キッチンペーパー"})]),
    # rule 2b: the adverbs of an action in no table move on with its tool; rule 11: not those of a state clause
    ("ヘラでぎゅっと押しつけながら3分焼く。", [("bake", {"T:ヘラ", "S:ぎゅっと", "S:3分"})]),
    ("パチパチと音が変わったら蓋を取る。", [("cover", set())]),
    # a list of objects is the relative clause's own (酢、しょうゆを合わせたたれ); a comparison (より) and an
    # ordinal (2回目) give no code
    ("しょうゆ、砂糖、酢を合わせたたれを添える。", [("mix", {"A:醤油", "A:砂糖", "A:酢", "F:たれ"}), ("serve", {"F:たれ"})]),
    ("鍋よりひと回り小さい皿をのせる。", [("transfer", {"U:皿"})]),
    ("2回目以降は卵を奥に寄せる。", [("transfer", {"F:卵"})]),
    ("好みの大きさに切る。", [("cut", set())]),
    # rule 4: the elided verb of a parallel phrase whose food an earlier verb took (…取って半分に、Yは…)
    ("しいたけは軸を取って半分に、キャベツはざく切りにする。",
     [("trim", {"F:しいたけ"}), ("cut", set()), ("cut", {"F:キャベツ"})]),
    ("ボウルに、キャベツは入れる。", [("add", {"U:ボウル", "F:キャベツ"})]),
    # a verb with no を-object acts on the subject of the state clause before it (アクが出たら取る: skim)
    ("アクが出たら取る。", [("skim", set())]),
    ("色が変わったら取り出す。", [("transfer", set())]),
    # an intransitive form of a listed operation (焼き色がつく) is a task as 〜たら or 〜まで only (rules 3, 14)
    ("焼き色がついたら裏返す。", [("bake", set()), ("flip", set())]),
    ("両面に焼き色がつき、火が通ったら取り出す。", [("transfer", set())]),
    ("キャベツはささがきにする。", [("cut", {"F:キャベツ"})]),  # が inside a word is no subject
    # a verb naming the result of the operation before it is that one act (result_verbs.tsv)
    ("しいたけは水に浸して戻す。", [("marinate", {"F:しいたけ", "A:水"})]),
    ("豚肉を焼いて、フライパンに戻す。", [("bake", {"F:豚肉"}), ("transfer", {"E:フライパン"})]),
    # a grip with a hand tool before another operation is part of it (grips.tsv); alone, 挟む is wrap
    ("トングで豚肉を挟んで裏返す。", [("flip", {"T:トング", "F:豚肉"})]),
    ("パンにキャベツを挟む。", [("wrap", {"F:パン", "F:キャベツ"})]),
    # rule 11: the adverbs of a state in a relative clause are not coded
    ("ぷくっとふくらんだところは菜箸でつぶす。", [("crush", {"T:菜箸"})]),
    # two removal idioms in one て-chain are one act (rule 2a): ザルにあげて水気を切る is one drain
    ("キャベツはザルにあげてしっかり水気を切る。", [("drain", {"F:キャベツ", "U:ザル", "S:しっかり"})]),
    ("玉ねぎは水気を切り、キャベツは水気を切る。", [("drain", {"F:玉ねぎ"}), ("drain", {"F:キャベツ"})]),
    # a verb measuring the noun after it (かぶるくらいの水) keeps a food coordinated before it
    ("鍋に豚肉とかぶるくらいの水を入れる。", [("add", {"E:鍋", "F:豚肉", "A:水"})]),
    ("キャベツとひたひたになるぐらいの水を鍋に入れる。", [("add", {"F:キャベツ", "A:水", "E:鍋"})]),
    ("玉ねぎが透き通るくらいまで炒める。", [("stir_fry", set())]),
    ("豆腐はキッチンペーパーで包む。", [("wrap", {"F:豆腐", "T:キッチンペーパー"})]),
    # explanations: an operation in a と/ば/ても/ことで clause that no instruction follows is no task
    ("小さめに切ると火の通りが早い。", []),
    ("ラップで包めば冷凍庫で2週間ほど持ちます。", []),
    ("下味をつけておくと、煮込んでも味がぼやけません。", []),
    ("焼きつけることで香ばしさが生まれます。", []),
    # ... while a hypothetical clause followed by an instruction is kept, unless a consequence given as a
    # reason (〜ので, 〜から) stands between: then it explains the instruction (clause_endings.tsv reason)
    ("卵を入れると、すぐに火を止める。", [("add", {"F:卵"}), ("heat_off", set())]),
    ("火を止めると余熱が残るので、すぐに器に盛る。", [("transfer", {"U:皿"})]),
    # which side faces where (orientations.tsv: 皮目を下にして) is a manner of the next verb: the side is no
    # object, the food before it is the next verb's (webstyle3 dev c03 step 5)
    ("キャベツを皮目を下にして並べる。", [("transfer", {"F:キャベツ"})]),
    ("豚肉は皮目を上にして皿に盛る。", [("transfer", {"F:豚肉", "U:皿"})]),
    ("キャベツを下にして豚肉をのせる。", [("transfer", {"F:キャベツ", "F:豚肉"})]),  # no part named: nothing dropped
    # a part marked から says which side goes first (webstyle4 dev t02 step 3, webstyle frozen b08 step 3)
    ("豚肉を皮目から入れる。", [("add", {"F:豚肉"})]),
    ("皮目に切り込みを入れる。", [("cut", {"F:皮目"})]),  # a part as a destination stays coded
    # 2回に分けて: the verb only says how the next one is done
    ("卵白に砂糖を2回に分けて加える。", [("add", {"F:卵白", "A:砂糖", "S:2回"})]),
    ("卵は卵黄と卵白に分ける。", []),
    # a manner clause of a listed operation keeps its を-object (test_stage_webpages10: 白身を切るように)
    ("菜箸で卵白を切るように混ぜる。", [("mix", {"T:菜箸"})]),
    # a topic (は) survives a clause whose verb is no operation
    ("玉ねぎは根元を残してくし形切りにする。", [("cut", {"F:玉ねぎ"})]),
    # a food word followed by て is the verb it spells (ふりかけ + て)
    ("塩をふりかけて10分置く。", [("sprinkle", {"A:塩"}), ("rest", {"S:10分"})]),
    # a quality suffix after a food is no food (粉っぽさ)
    ("生地を粉っぽさが残る程度に混ぜる。", [("mix", {"F:生地"})]),
    # a verb after the instrumental で or after a conjunctive て that is no auxiliary keeps its task
    ("キャベツを包丁で切る。", [("cut", {"F:キャベツ", "T:包丁"})]),
    ("バターをスプーンでかけながら焼く。", [("pour", {"A:バター", "T:スプーン"}), ("bake", set())]),
    ("しいたけは軸に沿って切る。", [("cut", {"F:しいたけ"})]),
    # ... while an auxiliary after て gives none (入れておく is one add)
    ("玉ねぎを入れておく。", [("add", {"F:玉ねぎ"})]),
    # a one-token word only spelled like a compound verb is none (こしらえる is not 漉し + らえる)
    ("生地をこしらえる。", []),
]


@pytest.mark.parametrize("sentence, expected", SEQUENCING)
def test_sequencing(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# Exclusion: the reason a sentence is left out, or None to keep it (spec section 2)

EXCLUSION = [
    # tips lines and notes
    ("POINT 弱火でじっくり焼く。", Exclusion.COMMENT),
    ("コツ：強火にしない。", Exclusion.COMMENT),
    ("※焦げやすいので注意。", Exclusion.COMMENT),
    # explanations and advice
    ("こうすることで味がしみ込みます。", Exclusion.COMMENT),
    ("ふんわりという感じです。", Exclusion.COMMENT),
    ("ぜひ試してみてください。", Exclusion.COMMENT),
    ("チーズをのせて焼いてみてね。", Exclusion.COMMENT),
    # the cook's words in quotes
    ("「ここで焦がさないのがコツです。」と料理家の先生。", Exclusion.COMMENT),
    # plugs and links (rule 16)
    ("他のレシピもどうぞ！", Exclusion.REFERENCE),
    ("たれの作り方はブログで紹介しています。", Exclusion.REFERENCE),
    ("レシピID:1234567もどうぞ。", Exclusion.REFERENCE),
    # conditionals beyond お好みで
    ("固いようなら水を足す。", Exclusion.CONDITIONAL),
    ("時間がない場合は電子レンジで加熱する。", Exclusion.CONDITIONAL),
    ("焦げていたら弱火にする。", Exclusion.CONDITIONAL),
    ("お好みでねぎを散らす。", Exclusion.CONDITIONAL),
    ("一晩置いたカレーを温め直す場合は、水を足して温める。", Exclusion.CONDITIONAL),
    ("大きければ半分に切る。", Exclusion.CONDITIONAL),
    # a conditional advice in a note, and a remark whose condition is no action
    ("※生地がべたつく場合は、手を水で濡らすと扱いやすくなります。", Exclusion.COMMENT),
    ("冷蔵で2日ほど、冷凍なら1か月ほど保存できます。", Exclusion.COMMENT),
    ("熱いうちに召し上がれ！", Exclusion.COMMENT),
    ("焼いても美味しいですよ。", Exclusion.COMMENT),
    ("残った汁はスープに使えますよ♪", Exclusion.COMMENT),
    # completion lines
    ("完成です！", Exclusion.NOT_PROCEDURE),
    ("肉じゃがの完成！", Exclusion.NOT_PROCEDURE),
    # explanations: a nominalised operation (〜のが/のは) that a remark is about, 〜ほど, results (仕上がります)
    ("あまり触らずに焼くのが、崩れないコツです。", Exclusion.COMMENT),
    ("肉を一度取り出すのは、かたくなるのを防ぐためです。", Exclusion.COMMENT),
    ("翌日はルウを足してカレーにするのもアリ！", Exclusion.COMMENT),
    ("ひだは5か所作ると、形がきれいに決まります。", Exclusion.COMMENT),
    ("白菜を使っても、同じようにおいしく作れます。", Exclusion.COMMENT),
    ("冷めても美味しいので、お弁当にもどうぞ。", Exclusion.COMMENT),
    ("細かく刻むほど、香りがよく移ります。", Exclusion.COMMENT),
    ("片栗粉をまぶしておくと、しっとり仕上がります。", Exclusion.COMMENT),
    ("水は指先につけて塗る程度で十分です。", Exclusion.COMMENT),
    ("加熱して酸味をとばすことで、味に丸みが出ます。", Exclusion.COMMENT),
    ("えびマヨのレシピもあわせてどうぞ。", Exclusion.REFERENCE),
    # contingencies and options inside a noun phrase
    ("皮が破れてしまったら、水をつけて貼り合わせる。", Exclusion.CONDITIONAL),
    ("お好みでしょうがのせん切りをのせる。", Exclusion.CONDITIONAL),
    ("辛いのが苦手な方は豆板醤を減らしてください。", Exclusion.CONDITIONAL),
    ("時間がある方は一晩寝かせてください。", Exclusion.CONDITIONAL),
    ("温め直すときは、鍋に移して中火にかける。", Exclusion.CONDITIONAL),
    ("お好みでどうぞ。", Exclusion.COMMENT),  # an option with no action is a remark
    ("あれば大葉を。", Exclusion.CONDITIONAL),  # ... an optional complemented add is conditional
    ("豚肉を焼くときに塩をふる。", None),
    # negatives: instructions are kept
    ("玉ねぎを炒め、火が通ると甘みが出ます。", None),
    ("強火で一気に炒めるのがポイントです。", Exclusion.COMMENT),
    ("焦げないように弱火で焼く。", None),
    ("フライパンが温まったら豚肉を焼く。", None),
    ("色が変わったら火を止める。", None),
    ("ボウルに卵を割り入れる。", None),
    ("塩をふって10分置く。", None),
]


@pytest.mark.parametrize("sentence, expected", EXCLUSION)
def test_exclusion(stages, sentence, expected):
    assert reason_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# Step headings (spec 3a rule 9; issue 8 item 1): a whole step in, its sentences and reasons out

HEADINGS = [
    ("野菜を炒める 鍋に油を熱し、玉ねぎを炒める。",
     [("野菜を炒める", Exclusion.NOT_PROCEDURE), ("鍋に油を熱し、玉ねぎを炒める。", None)]),
    ("野菜を炒める\u3000鍋に油を熱し、玉ねぎを炒める。",
     [("野菜を炒める", Exclusion.NOT_PROCEDURE), ("鍋に油を熱し、玉ねぎを炒める。", None)]),
    ("牛乳を加えて煮る牛乳を加えて弱火で煮る。",
     [("牛乳を加えて煮る", Exclusion.NOT_PROCEDURE), ("牛乳を加えて弱火で煮る。", None)]),
    ("(3)カリッと焼く フライパンに豚肉を入れて焼く。",
     [("カリッと焼く", Exclusion.NOT_PROCEDURE), ("フライパンに豚肉を入れて焼く。", None)]),
    ("準備 じゃがいもは皮をむく。", [("準備", Exclusion.NOT_PROCEDURE), ("じゃがいもは皮をむく。", None)]),
    ("下ごしらえ：玉ねぎは薄切りにする。",
     [("下ごしらえ", Exclusion.NOT_PROCEDURE), ("玉ねぎは薄切りにする。", None)]),
    ("4. 卵を割りほぐす。", [("卵を割りほぐす。", None)]),  # a repeated step number
    ("焼き加減を確認 竹串を刺して透明な汁が出たら取り出す。",
     [("焼き加減を確認", Exclusion.NOT_PROCEDURE), ("竹串を刺して透明な汁が出たら取り出す。", None)]),
    # negatives: no heading
    ("塩 こしょうをふる。", [("塩 こしょうをふる。", None)]),
    ("炒めた野菜を皿に盛る。", [("炒めた野菜を皿に盛る。", None)]),
    ("(1)のボウルに卵を割り入れる。", [("(1)のボウルに卵を割り入れる。", None)]),
    ("玉ねぎを切る。", [("玉ねぎを切る。", None)]),
    # fused headings (no separator): a verb heading followed at once by another verb, an adnominal,
    # an adverb, a step reference, or a heading noun followed at once by the text
    ("鍋を用意する同じ鍋に油を入れる。", [("鍋を用意する", Exclusion.NOT_PROCEDURE), ("同じ鍋に油を入れる。", None)]),
    ("野菜を切るキャベツはざく切りにする。",
     [("野菜を切る", Exclusion.NOT_PROCEDURE), ("キャベツはざく切りにする。", None)]),
    ("形を整える巻き終わったら皿に取り出す。",
     [("形を整える", Exclusion.NOT_PROCEDURE), ("巻き終わったら皿に取り出す。", None)]),
    ("仕上げる2の玉ねぎを加える。", [("仕上げる", Exclusion.NOT_PROCEDURE), ("2の玉ねぎを加える。", None)]),
    ("たれを作るしょうゆと砂糖を混ぜる。", [("たれを作る", Exclusion.NOT_PROCEDURE), ("しょうゆと砂糖を混ぜる。", None)]),
    ("卵の下ごしらえ卵は溶いておく。", [("卵の下ごしらえ", Exclusion.NOT_PROCEDURE), ("卵は溶いておく。", None)]),
    ("味付け 塩をふる。", [("味付け", Exclusion.NOT_PROCEDURE), ("塩をふる。", None)]),
    # headings in brackets or between two marks, with or without a space
    ("【下ごしらえ】キャベツはざく切りにする。",
     [("【下ごしらえ】", Exclusion.NOT_PROCEDURE), ("キャベツはざく切りにする。", None)]),
    ("＜煮る＞鍋に水を入れて火にかける。", [("＜煮る＞", Exclusion.NOT_PROCEDURE), ("鍋に水を入れて火にかける。", None)]),
    ("～盛り付け～ 器に盛る。", [("～盛り付け～", Exclusion.NOT_PROCEDURE), ("器に盛る。", None)]),
    ("★下味をつける★豚肉に塩をふる。", [("★下味をつける★", Exclusion.NOT_PROCEDURE), ("豚肉に塩をふる。", None)]),
    # ... a bracket followed by a particle is a group mark or a step reference
    ("【1】のキャベツを炒める。", [("【1】のキャベツを炒める。", None)]),
    # ... but a verb modifying a time, formal or cookware noun is a relative clause, not a heading
    ("豚肉を焼く場合は、弱火にする。", [("豚肉を焼く場合は、弱火にする。", Exclusion.CONDITIONAL)]),
    ("卵を焼くフライパンに油をひく。", [("卵を焼くフライパンに油をひく。", None)]),
    ("キャベツをゆでる湯に塩を入れる。", [("キャベツをゆでる湯に塩を入れる。", None)]),
    ("玉ねぎを炒める時間を計る。", [("玉ねぎを炒める時間を計る。", None)]),
]


@pytest.mark.parametrize("step, expected", HEADINGS)
def test_step_headings(step, expected):
    text = "テスト\n[ingredients]\n" + "\n".join(INGREDIENTS) + "\n[steps]\n1. 玉ねぎを切る。\n2. " + step + "\n"
    analysis = analyze_text(text)
    got = [(s.text, s.excluded) for s in analysis.steps[1].sentences]
    assert got == expected


def test_a_heading_gives_no_task_and_its_foods_do_not_leak(stages):
    analysis = analyze_text("テスト\n[ingredients]\n" + "\n".join(INGREDIENTS) +
                            "\n[steps]\n1. 野菜を炒める 鍋に油を熱し、玉ねぎを炒める。\n")
    tasks = analysis.steps[0].tasks
    assert [t.operation for t in tasks] == ["heat", "stir_fry"]
    assert all("野菜" not in {c.word for c in t.codes} for t in tasks)


def test_a_reference_to_a_mixed_group_is_one_product():
    """Spec 3a rule 10: 「2の生地」 after the group 生地 was mixed in step 2 is F:@2|生地, not its members."""
    analysis = analyze_text("テスト\n[ingredients]\n(生地)\n薄力粉 100g\n卵 1個\n[steps]\n1. 下ごしらえをする。\n"
                            "2. 生地の材料を混ぜる。\n3. 2の生地を流し入れる。\n")
    pour = analysis.steps[2].tasks[0]
    assert pour.operation == "pour"
    assert [(c.type.value, c.word, c.ref) for c in pour.codes] == [("F", "生地", 2)]


def test_a_temporal_clause_restates_the_operation_of_the_sentence_before():
    """Spec 3a rule 13: 「…煮る。」 then 「煮えたら器に盛る」 is one simmer, then transfer."""
    analysis = analyze_text("テスト\n[ingredients]\n" + "\n".join(INGREDIENTS) +
                            "\n[steps]\n1. じゃがいもを鍋で煮る。\n2. じゃがいもが煮えたら器に盛る。\n")
    assert [t.operation for t in analysis.steps[1].tasks] == ["transfer"]


def test_with_another_operation_between_the_temporal_clause_is_a_task_again():
    analysis = analyze_text("テスト\n[ingredients]\n" + "\n".join(INGREDIENTS) +
                            "\n[steps]\n1. じゃがいもを鍋で煮て、塩をふる。\n2. じゃがいもが煮えたら器に盛る。\n")
    assert [t.operation for t in analysis.steps[1].tasks] == ["simmer", "transfer"]



def test_each_reference_in_a_list_keeps_its_own_step():
    """「1の玉ねぎ、2のパン粉」: F:@1|玉ねぎ and F:@2|パン粉, not パン粉 under step 1."""
    analysis = analyze_text("テスト\n[ingredients]\n玉ねぎ 1個\nパン粉 10g\n[steps]\n1. 玉ねぎを切る。\n2. パン粉を浸す。\n"
                            "3. 1の玉ねぎ、2のパン粉を加える。\n")
    add = analysis.steps[2].tasks[0]
    assert sorted((c.word, c.ref) for c in add.codes) == [("パン粉", 2), ("玉ねぎ", 1)]


@pytest.mark.parametrize("title, expected", [("ポークカレー", [("F", "カレー")]), ("肉じゃが", [("A", "カレールウ")])])
def test_a_prefix_that_names_the_dish_is_not_the_ingredient(title, expected):
    """カレー is a prefix of カレールウ: in ポークカレー it is the dish being made (head-final compounds)."""
    analysis = analyze_text(f"{title}\n[ingredients]\nカレールウ 1箱\n[steps]\n1. カレーを器に盛る。\n")
    codes = [(c.type.value, c.word) for t in analysis.steps[0].tasks for c in t.codes if c.type.value in "AF"]
    assert codes == expected


# --------------------------------------------------------------------------
# Alternatives over several sentences (spec 3a rule 8) and kana verbs UniDic splits (respellings.tsv)

def _step_reasons(step: str) -> list[Exclusion | None]:
    text = "テスト\n[ingredients]\n" + "\n".join(INGREDIENTS) + "\n[steps]\n1. " + step + "\n"
    return [s.excluded for s in analyze_text(text).steps[0].sentences]


@pytest.mark.parametrize("step, expected", [
    ("豚肉を焼く。量が多い場合は、2回に分けて焼く。その際は、1回目をバットに取り出しておく。",
     [None, Exclusion.CONDITIONAL, Exclusion.CONDITIONAL]),
    ("豚肉を焼く。ホットプレートで焼く場合は、200℃に予熱する。あとは同様に焼く。",
     [None, Exclusion.CONDITIONAL, Exclusion.CONDITIONAL]),
    # ... a continuation word after an instruction is an instruction
    ("豚肉を焼く。キャベツも同様に焼く。", [None, None]),
])
def test_an_alternative_runs_over_the_sentences_that_continue_it(step, expected):
    assert _step_reasons(step) == expected


@pytest.mark.parametrize("sentence, expected", [
    ("キャベツに塩をふって軽くもみ、10分置く。", "キャベツに塩をふって軽く揉み、10分置く。"),
    ("手でもみます。", "手で揉みます。"),
    ("よくもんでおく。", "よく揉んでおく。"),
    # negatives: a word that only contains the kana, and a verb UniDic reads right
    ("もみじおろしを添える。", "もみじおろしを添える。"),
    ("もみのりを散らす。", "もみのりを散らす。"),
    ("よくもみ込む。", "よくもみ込む。"),
])
def test_kana_verbs_that_unidic_splits_are_respelled(sentence, expected):
    from kitchen_planner.analysis.pipeline import respell
    assert respell(sentence) == expected


def test_a_respelled_verb_gives_its_task():
    text = "テスト\n[ingredients]\n" + "\n".join(INGREDIENTS) + "\n[steps]\n1. キャベツに塩をふって軽くもみ、10分置く。\n"
    sentence = analyze_text(text).steps[0].sentences[0]
    assert [t.operation for t in sentence.tasks] == ["sprinkle", "knead", "rest"]
    assert sentence.text == "キャベツに塩をふって軽くもみ、10分置く。"  # the text as written


@pytest.mark.parametrize("step", [
    "強火で炒めるほうが香ばしく仕上がる。",  # ほう: the head of a relative clause
    "豚肉を焼く目安は3分。",
    "鍋に入れる順番は、キャベツ、玉ねぎの順。",  # a list completed as add' does not carry a heading out
    "キャベツをゆでる湯に塩を入れる。",  # a food followed by に: the medium of a relative clause
    "豚肉を焼くたびに油をひく。",
])
def test_a_verb_modifying_the_next_noun_is_no_fused_heading(step):
    text = "テスト\n[ingredients]\n" + "\n".join(INGREDIENTS) + "\n[steps]\n1. " + step + "\n"
    assert [s.text for s in analyze_text(text).steps[0].sentences] == [step]



def test_the_field_by_field_copies_of_codes_and_items_keep_every_other_field():
    """extraction._with_role and _with_codes are dataclasses.replace written out: with every field set to a
    value other than its default, each changes only what it is given (a field added to Code or Item and not to
    them fails here)."""
    import dataclasses

    from kitchen_planner.analysis import extraction
    from kitchen_planner.types import Code, Item, ItemKind, Role, VocabEntry

    code = Code(CodeType.F, 7, "鶏肉", "肉", role=Role.TARGET, ref=2, start=5, inferred=True)
    assert [f.name for f in dataclasses.fields(Code)] == \
        ["type", "id", "word", "surface", "role", "ref", "start", "inferred"]
    assert extraction._with_role(code, Role.TOOL) == dataclasses.replace(code, role=Role.TOOL)
    entry = VocabEntry(CodeType.V, 3, "焼く")
    item = Item(kind=ItemKind.CODE, first=1, last=3, surface="肉を", codes=(code,), entries=(entry,),
                particle="を", via="ingredient", noun_like=True, conj_form="連用形-一般")
    assert [f.name for f in dataclasses.fields(Item)] == \
        ["kind", "first", "last", "surface", "codes", "entries", "particle", "via", "noun_like", "conj_form"]
    other = (dataclasses.replace(code, word="豚肉"),)
    assert extraction._with_codes(item, other, "に") == dataclasses.replace(item, codes=other, particle="に")
