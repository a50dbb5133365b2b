"""Exclusion reasons from the shape of a sentence (spec section 2, 3a rule 8).

Sequencing decides first (:func:`kitchen_planner.analysis.sequencing.decide_exclusion`): which sentences carry
tasks, which are remarks, options or notes.  This stage looks at the sentence's shape, read from its UniDic
tokens against ``vocab/phrases/remark_shapes.tsv``, and settles what that first decision leaves open:

- a sentence with no operation that makes a statement to the reader (a noun, adjective, adverb or nominalised
  clause before a final particle or copula: 「…がいちばんよ」, 「…が目安じゃね」, 「…抜けるんよ」, 「…ようにな」) or gives
  a reason (〜ので, 〜から, 〜けん) is a ``comment``, not an action that is no cooking;
- a sentence whose every task lies in reason clauses (「…冷めたら…なるけん、手早うな」), or that ends on a reason
  (「…入れたら固まってしまうけんね」), explains and instructs nothing: ``comment``;
- a sentence with no operation whose last clause tells what happens to a subject marked が, with no を-object
  (「このひと手間で仕上がりが全然違います」), describes: ``comment``, not an instruction of no cooking;
- a sentence with no operation in the past tense (「…よう作りよった」) is the author's account, and one with a
  negative purpose (「焦げつかんように、…ゆすってやってな」) a warning: both ``comment``;
- a sentence whose every task lies before a concession 〜ても (「…ふきんを広げて、その上でやっても形がきれいに
  まとまるよ」) remarks on an alternative: ``comment``;
- a sentence with no operation framed by an act (「洗うときは、…ようにしてな」, 「〜する際は」) is advice on doing that act,
  a ``comment``, not an option that hangs on a judgement;
- a line under a bracketed tips label (「【ポイント】…」, vocab/phrases/tips.tsv) is a ``comment``, text right after
  the bracket too;
- a line under a reader's-comment label (「コメント：いつも参考にしています」) is a ``comment``, also where it names a
  recipe or a page;
- washing or tidying the cook's hands and tools (「使った道具は洗っておく」, remark_shapes.tsv cleanup), with no food
  among the tasks' codes, is ``no-cooking``;
- a heading on its own line (a step label 「STEP 3」; a heading in brackets 「【仕上げ】」, 「＜たれを作る＞」; a heading
  word of vocab/phrases/headings.tsv 「下準備」) is ``not-procedure`` (rule 9), not a remark or no cooking;
- tasting on its own (「ここで味見を。」) is ``no-cooking`` (rule 8), not a remark;
- a sentence whose every task follows a judgement of a state (an adjective or ない/たい in a conditional form:
  「かたかったら水を足してね」, 「薄ければ塩を足す」, 「よかったらねぎを散らして」) is ``conditional`` (rule 8), not a
  temporal clause (焼き目がついたら) as sequencing reads 〜たら;
- a sentence with no operation whose predicate changes an amount to taste (「甘さは砂糖の量で調整してください」,
  「辛いのが好きな方は豆板醤を増やしてね」) remarks on the quantities, and one whose predicate tells the reader to eat
  (「熱いうちにお召し上がりください」) suggests how to serve: both ``comment``, not no-cooking or conditional;
- a sentence with no verb that offers a named food as an option (「紅しょうがはお好みでどうぞ」) is that food added
  as an option: ``conditional`` (rule 8; 「お好みでどうぞ」 alone, naming no food, stays a remark);
- a credit line (a copyright line in Latin letters, 「©2025 …」; a byline, 「この記事を書いた人：…」) is a ``comment``
  (rule 16), not text with no cooking nor a pointer;
- a sentence whose tasks explain a consequence (a clause in 〜と/〜ば, then a predicate that is no operation, with no
  を-object, and no request: 「よく冷やしてから切ると、きれいに切れます」) is a ``comment``;
- a question to the reader (「なぜ最初に塩を振るのか。」, 「作ってみませんか？」) is a ``comment``, whatever it names;
  with no operation, what is said (〜と言われます) and what varies (〜によって) are comments too;
- a sentence whose every task lies in a relative clause whose head is the subject (が) of a predicate that is no
  operation (「塩を振るタイミングが、味を左右します」) describes that act: ``comment``;
- a sentence whose predicate says which food or tool to use (使う, 用いる) and whose every task lies in a relative
  clause of the thing used (「ひき肉は冷蔵庫から出したばかりの冷たいものを使ってください」) chooses: ``comment``;
- a sentence whose predicate stands for an operation instructed before (行う, やる) and whose every task lies in a
  reason clause or in the state it is to be done in (「…ので、必ず火から下ろした状態で行ってください」) advises on
  that operation: ``comment``;
- in context (:func:`refine_in_context`, the sentence before in the step): a sentence that gives a reason and
  repeats operations and foods of the sentence just before (「…弱火で炒める。」「豆板醤は焦げやすいので、必ず弱火で
  炒めてください。」) is that instruction's explanation, a ``comment``; after a test whose outcome hangs on 〜ば
  (「竹串を刺して何もついてこなければ焼き上がり。」), a sentence that opens on a state clause and asks for more
  (「生地がついてきたら、さらに30秒焼いて」) is the other outcome, ``conditional``;
- a sentence whose predicate is a noun or adjective in the past (「…焼きすぎて、…という大失敗でした」) is the author's
  account, a ``comment``, whatever operations its clauses name;
- a sentence with no operation whose predicate asks the reader to act after a conditional form of a verb (an event
  seen: 「皮がくっついたら、無理にはがさずにもう少し待て」, remark_shapes.tsv event and consequence) is an action that
  hangs on it, ``conditional``; one that states a result (「すっとつぶれたら煮えとるよ」) stays no-cooking;
- a sentence that ends on a noun right after its subject, with no copula (「…くらいがベスト」, 「←これ大事」,
  「…くらいが焼きどき」, a verb fused into the noun giving no task), states: ``comment``; so does a question naming
  foods with no verb (「みんなは卵とろとろ派？」) and a sentence with no operation that names eating (「ハーブは食べないで、
  よけてください」, remark_shapes.tsv eating);
- care after the meal (「食べ終わったスキレットは、…油を塗っておく」, remark_shapes.tsv aftermeal) is after the fact
  (rule 8), and a use of the dish suggested, its tasks acting on no food but putting it into a food marked 〜にも
  (「お弁当にも入れてね」, remark_shapes.tsv also), is no step: both ``comment``, whatever operations they name;
  after a class's tasting (試食がすんだら, aftermeal) too, and washing the pan right after the dish is served into a
  皿 or 器 (in context: 「皿に盛り付ける。」「フライパンは冷めてから洗う。」);
- a check of the food's state, a probe with a を-object in a て-clause, then what is seen under 〜ば/〜たら with its own
  subject, then a noun (「菜箸の先に卵液をつけて、ジュッと音がすれば適温です」), is ``no-cooking`` as tasting (rule 8);
- a sentence whose every task lies inside an embedded question (「りんごを入れるかどうかは家庭によって分かれます」,
  「大きさがどう変わったか、班で話し合おう」) instructs none of them: it is read as a sentence with no operation;
- the writer as the topic (「私はここで面取りまでしちゃいます」, remark_shapes.tsv writer) with no request is the writer's
  habit, a ``comment``; a top-up after something runs out (「途中で水がなくなったら、熱湯を少し足す」, shortage and
  topup) is ``conditional``; with no operation, every verb negated or a manner (「ぐるぐる混ぜないで、下からすくうように」)
  is advice, a ``comment``.  A storage note under its label (保存：…) is a tips line (tips.tsv); a bracketed label
  over remarks only (【昔の分量】) is settled in the pipeline;
- (session 10) a remedy after too much (「煮詰まりすぎたら、水を足す」, remark_shapes.tsv excess) and a sentence whose
  every task is done to foods chosen by their state (「大きいものは半分に切る」, selection) are ``conditional``, as after
  a judgement; where a shortage is the sentence's only condition (conditionals.tsv 少なくなったら), only a top-up stays
  conditional (「汁気が少なくなったら火を止める」 is a temporal clause, kept); a state approved with no operation
  (「表面にツヤがあればOK」, approval) is a ``comment``; the writer's account in the past (「今回は…しました」, account),
  the writer's household as the topic (「うちでは…加えます」, household) and the writer's own case (「私なら…」,
  hypothetical) are ``comment``; a wish that the text helps (「参考になれば幸いです」, helpful) is a ``comment``, not a
  reference; an option over an operation before an invitation to eat tried (「お好みで卵黄をのせて、食べてみて」) is
  ``conditional``;
- (session 11) repeating the steps before (「これを4〜5回繰り返す」, remark_shapes.tsv repeat) and what is left with no
  operation, under a condition too (「残りは卵焼きにでもして」, leftover) are ``comment``; an option's ば (あれば) opens
  no consequence (「…解凍し、背ワタがあれば取る」 is kept); a probe check with its tool marked で or 何も seen
  (「竹串で刺して生地がつかなければOK」) is ``no-cooking``, and a task in a clause before the probe keeps the
  sentence; a て-clause with its own subject (「米粉が水分を吸って、生地が…」) is no act of the cook's, so the sentence
  describes (``comment``); a variant for readers named by an allergy in the opening topic (「大豆アレルギーの方は、
  …に代えてください」) is ``conditional``; a ※ mark or a bracketed tips label (【注意】) opens a note, never a step
  title (:func:`opens_a_note`, read by the pipeline's heading split);
- (session 12) an operation or a substitute permitted (「仕上げに粉チーズを振ってもよい」, 「塩でも大丈夫です」,
  「…でも代用できます」, remark_shapes.tsv permission), every task inside the permitted clause, is ``conditional`` (an
  optional action); not after a negation (〜なくても), a tool used (〜を使っても, no operation), a food left out
  (omission), in a ※ note, a quotation, brackets, after the meal or in the writer's account; a safety reminder or an
  adult's help with no operation (「大人の人と一緒にやろう」, safety, read by dictionary form so hiragana おとな counts), a
  plain verb and よ with no operation (「遠足にも持っていけるよ」), a prohibition noun as the predicate (「焦がすは禁物
  なり」, prohibition) and work already done (「カット済みです」, done) are ``comment``; a sentence whose every clause
  ends on a verb that works an appliance (「…を本体に取り付け、内鍋をセットする」, appliance) is ``no-cooking``, whatever a
  compound noun inside it reads as.
- (session 13, vocab/phrases/exclusion_predicates.tsv: the final predicate by kind) with no operation, a copula
  after a noun or a verb of state as the predicate (「…何よりの修行でございます」, 「…雨の音にも似ております」) states,
  a ``comment``; a verb's 〜たら/〜ては/〜ちゃ/〜と then only a word that forbids it (「混ぜすぎたらあかんで」,
  forbidding; not after a negation, 〜ないとダメ) is a warning, and every task before a 〜たら whose predicate is a
  result (「これ入れたら、ふわっふわになんねん」, result) tells what comes of it: both ``comment``; an operation named
  only by a verbal noun as the topic of a copula (「栗の皮むきは…仕事です」) is talked about, a ``comment``; a line that
  is a markdown heading (「**卵液を作る**」, 「## 生地を作る」) is ``not-procedure`` (rule 9), not a note; a sentence that
  ends on どうぞ with every task in a relative clause (「キンキンに冷えたビールと一緒にどうぞ」) is a serving
  suggestion, a ``comment``; with no operation, a practice told (〜ております, 〜てまいります, progressive), a subject
  that is no person acting on an object (「このひと手間が味を左右いたします」, person) and advice on the work (「…作業
  すること」, work) are ``comment``, and an evaluation after 〜ても (「お好みの野菜でアレンジしても楽しい」) is a
  ``comment`` under an option too; a 〜たら inside a reason clause (「焦がしたら苦うなるけん、気いつけてな」) opens no
  event; a pictograph before a heading word (「🥣 下ごしらえ」) decorates it as ■ does.
- (session 14, docs/analysis-exclusions-session14.md) a probe check that ends on a completion word (「竹串を刺して、
  …出れば焼き上がり」) or tells the sign as a degree (「…浮いてくるくらいが目安です」, exclusion_predicates.tsv degree) is
  ``no-cooking``, as tasting; before a completion word, a task on a food or with no tool put in keeps the sentence
  (「卵を回し入れて、…固まれば完成です」); a step label said alone (「ステップ4。」, 「手順5です。」) is ``not-procedure``;
  a saying verb in a request (「「次」と言ってください」), a question that works an appliance (「タイマーをセットします
  か？」) and, with no task, a report of a setting (「タイマーを15分にセットしました」) are ``no-cooking``; a heading word
  decorated on both sides (「◆下ごしらえ◆」) is a heading.
"""

from __future__ import annotations

import dataclasses
import functools
import re
import unicodedata
from collections.abc import Iterator
from dataclasses import dataclass

from kitchen_planner.analysis.phrases import default_phrases
from kitchen_planner.analysis.sequencing import _NOTE_MARKS as _NOTE_LINE_MARKS  # ※, ★, ☆, *, ＊: a note line
from kitchen_planner.analysis.sequencing import ExclusionDecision, SentenceTasks
from kitchen_planner.analysis.textnorm import fold_width, has_japanese
from kitchen_planner.types import CodeMatch, CodeType, Exclusion, Morpheme, Role

_SYMBOLS = ("補助記号", "記号", "空白")
# The parts of speech a statement's predicate has before its final particle or copula (noun, adjective,
# adverb, a nominalised clause 〜ん/〜の, or a fragment ending on a particle 〜までね); a verb, an auxiliary such as
# ない/た/ます or the request form 〜て makes it an instruction or an account instead.
_STATEMENT_POS = ("名詞", "代名詞", "形状詞", "形容詞", "副詞", "接尾辞", "連体詞")
_NOT_STATEMENT_PARTICLES = ("接続助詞", "終助詞")
_CLOSING_BRACKETS = "】]］>＞》〉"
_FOOD_TYPES = (CodeType.A, CodeType.F)
# What washing up after serving the dish (盛る into a 皿 or 器, 添える) does (洗う, ふく, 冷ます before washing): clean-up
# after the fact, spec 3a rule 8.
_CLEANS = ("wash", "wipe", "rest")
# Marks that decorate a label at a line's start (★ポイント★, ■コツ, ◆MEMO); a group mark before an ingredient
# (★を加える) is no label, and a tips label is no ingredient.
_DECORATIONS = "★☆■□●○◆◇▼▽▲△♦◎＊*※♪・"
_OPENING_BRACKETS = "＜<《〈［[〔"  # ＜POINT＞: a tips label in brackets other than 【】 (tips.tsv lists 【ポイント】)
_LABEL_SEPARATORS = "：:"
_LABEL_MAX_CHARS = 12
# A page number pointed to (→P.23, 作り方はp.45, （→P12）): a reference to another page (spec 3a rule 16); STEP.1 is
# no pointer (a Latin letter before the P).
# (the lookahead first is the same pattern, every match starting so: it lets the engine leave other positions at once)
_PAGE_POINTER = re.compile(r"(?=[→PpＰｐ])(?:(?:→\s*|(?<![A-Za-zＡ-Ｚａ-ｚ]))[PpＰｐ]\s*[.．]\s*[0-9０-９]|→\s*[PpＰｐ]\s*[0-9０-９])")


@dataclass(frozen=True)
class _Shapes:
    finals: frozenset[str]
    reasons: tuple[str, ...]  # longest first
    advice: frozenset[str]
    tasting: tuple[str, ...]
    warnings: tuple[str, ...]
    concessions: tuple[str, ...]
    cleanup: tuple[str, ...]
    reader_labels: tuple[str, ...]
    bracketed_tips: tuple[str, ...]  # tips.tsv labels written in brackets (【ポイント】): text may follow at once
    tips_labels: frozenset[str]  # every tips.tsv label (POINT, Tips): alone in Latin letters, still a label
    judgement: frozenset[str]
    obligation: frozenset[str]
    adjust: frozenset[str]
    eating: frozenset[str]
    serving: frozenset[str]
    editorial: tuple[str, ...]
    byline: tuple[str, ...]
    information: tuple[str, ...]
    address: frozenset[str]
    tips_as_topic: tuple[str, ...]
    nominalisers: frozenset[str]
    proverbs: frozenset[str]
    states: frozenset[str]
    more: tuple[str, ...]
    uses: frozenset[str]
    makes: frozenset[str]
    questions: frozenset[str]
    hearsay: tuple[str, ...]
    depends: tuple[str, ...]
    alternatives: frozenset[str]
    potential: frozenset[str]
    leftovers: tuple[str, ...]
    events: frozenset[str]  # 〜たら, 〜ば, 〜場合は after a verb: what is seen happening
    after_meal: tuple[str, ...]  # 食べ終わった: after the fact
    also: tuple[str, ...]  # にも after a food the dish goes into: another use suggested
    writers: frozenset[str]  # 私, 僕: the first person as the topic
    households: frozenset[str]  # 我が家, うち: the writer's household as the topic
    selections: frozenset[str]  # もの, の: the formal noun of a selection by state (大きいものは)
    repeats: frozenset[str]  # 繰り返す: the steps before done again
    helpful: tuple[str, ...]  # 参考になれば: a wish that the text helps, no pointer
    hypothetical: frozenset[str]  # 私なら: the writer's own case
    shortages: tuple[str, ...]  # なくなっ, 減っ: something running out, the text before たら/ば
    topups: frozenset[str]  # 足す: adding more of it
    excess: frozenset[str]  # 過ぎる: a degree, too much
    approvals: frozenset[str]  # OK, 大丈夫: a state approved
    accounts: frozenset[str]  # 今回, 昔, 母: a topic placing the sentence in the past or another kitchen
    step_label: re.Pattern  # 「STEP 3」, 「手順2」 alone on a line
    headings: frozenset[str]  # headings.tsv: 下準備, 仕上げ
    requests: tuple[str, ...]
    options: tuple[str, ...]  # conditionals.tsv clause and framing markers (お好みで, あれば)
    conditions: tuple[str, ...]  # conditionals.tsv sentence, clause and framing markers, and condition_words.tsv
    pointers: tuple[str, ...]  # pointers.tsv: what a reference points to (レシピ, ページ)
    marked_tips: re.Pattern  # a tips.tsv label after decoration marks (★ポイント★, ■コツ)
    permissions: frozenset[str]  # よい, OK, 大丈夫, 代用 after 〜ても/〜でも: an operation or substitute permitted
    safety: frozenset[str]  # 大人, 約束, 火傷: a safety reminder
    prohibitions: frozenset[str]  # 禁物, 厳禁: the act named is forbidden
    done: frozenset[str]  # 済み: the operation is already done
    appliance: frozenset[str]  # 取り付ける, セット, 押す: a clause that works an appliance
    omissions: frozenset[str]  # 抜く, 省く: leaving a food out, permitted (no optional act)
    controls: frozenset[str]  # スイッチ, 電源, ボタン: an appliance's control, the object of a clause that works it


@functools.lru_cache(maxsize=1)
def _shapes() -> _Shapes:
    table = default_phrases()["remark_shapes"]
    return _Shapes(finals=frozenset(table.patterns("final")), reasons=table.patterns("reason"),
                   advice=frozenset(table.patterns("advice")), tasting=table.patterns("tasting"),
                   warnings=table.patterns("warning"), concessions=table.patterns("concession"),
                   cleanup=table.patterns("cleanup"), reader_labels=table.patterns("reader"),
                   bracketed_tips=tuple(p for p in default_phrases()["tips"].patterns() if p[-1:] in _CLOSING_BRACKETS),
                   tips_labels=frozenset(default_phrases()["tips"].patterns()),
                   judgement=frozenset(table.patterns("judgement")), obligation=frozenset(table.patterns("obligation")),
                   adjust=frozenset(table.patterns("adjust")), eating=frozenset(table.patterns("eating")),
                   serving=frozenset(table.patterns("serving")), editorial=table.patterns("editorial"),
                   byline=table.patterns("byline"), information=table.patterns("information"),
                   address=frozenset(table.patterns("address")), tips_as_topic=table.patterns("tip"),
                   nominalisers=frozenset(table.patterns("nominal")), proverbs=frozenset(table.patterns("proverb")),
                   states=frozenset(table.patterns("state")), more=table.patterns("more"),
                   uses=frozenset(table.patterns("use")), makes=frozenset(table.patterns("make")),
                   questions=frozenset(table.patterns("question")), hearsay=table.patterns("hearsay"),
                   depends=table.patterns("depends"), alternatives=frozenset(table.patterns("alternative")),
                   potential=frozenset(table.patterns("potential")), leftovers=table.patterns("leftover"),
                   events=frozenset(table.patterns("event")), after_meal=table.patterns("aftermeal"),
                   also=table.patterns("also"), writers=frozenset(table.patterns("writer")),
                   households=frozenset(table.patterns("household")),
                   selections=frozenset(table.patterns("selection")), helpful=table.patterns("helpful"),
                   repeats=frozenset(table.patterns("repeat")),
                   hypothetical=frozenset(table.patterns("hypothetical")),
                   shortages=table.patterns("shortage"), topups=frozenset(table.patterns("topup")),
                   excess=frozenset(table.patterns("excess")), approvals=frozenset(table.patterns("approval")),
                   accounts=frozenset(table.patterns("account")),
                   step_label=re.compile(rf"^\s*(?:{table.alternation('steplabel')})[\s\d.．:：#＃\-－)）]*"
                                         r"(?:(?<=\d)(?:です|だ)?[\s。！!]*)?$"),  # ステップ3。, 手順3です。
                   headings=frozenset(default_phrases()["headings"].patterns()),
                   requests=table.patterns("consequence"),
                   options=default_phrases()["conditionals"].patterns("clause", "framing"),
                   conditions=default_phrases()["conditionals"].patterns("sentence", "clause", "framing") +
                   default_phrases()["condition_words"].patterns(),
                   pointers=default_phrases()["pointers"].patterns(),
                   marked_tips=re.compile(rf"^[{re.escape(_DECORATIONS + _OPENING_BRACKETS)}\s]+(?:{default_phrases()['tips'].alternation()})"
                                          r"(?![A-Za-z\u3040-\u30ff\u4e00-\u9fff])"),
                   permissions=frozenset(table.patterns("permission")), safety=frozenset(table.patterns("safety")),
                   prohibitions=frozenset(table.patterns("prohibition")), done=frozenset(table.patterns("done")),
                   appliance=frozenset(table.patterns("appliance")), omissions=frozenset(table.patterns("omission")),
                   controls=frozenset(table.patterns("appliance_control")))


def refine_exclusion(text: str, morphemes: tuple[Morpheme, ...], result: SentenceTasks,
                     decision: ExclusionDecision, matches: tuple[CodeMatch, ...] = ()) -> ExclusionDecision:
    """The exclusion of one sentence, its reason settled by the sentence's shape (see the module's rules);
    ``matches`` are the sentence's codes (to see whether it names a food)."""
    reason = decision.reason
    shapes = _shapes()
    all_complemented = all(t.complemented for t in result.tasks)  # (no task, or each a complemented add)
    if reason is Exclusion.NO_COOKING and not has_japanese(text) and any(p in text for p in shapes.editorial):
        return ExclusionDecision(Exclusion.COMMENT, "a copyright or credit line (spec 3a rule 16)")
    if reason is Exclusion.NO_COOKING and not has_japanese(text) and \
            text.strip().strip(_DECORATIONS + _OPENING_BRACKETS + _CLOSING_BRACKETS + "!！:： 　") in shapes.tips_labels:
        return ExclusionDecision(Exclusion.COMMENT, "a tips label on its own (Point!), as 【ポイント】")
    if reason in (None, Exclusion.NO_COOKING, Exclusion.COMMENT) and all_complemented and \
            shapes.step_label.match(fold_width(text)):  # 手順2: read as a step reference, a complemented add
        return ExclusionDecision(Exclusion.NOT_PROCEDURE, "a step label on its own (STEP 3): a heading")
    if reason is not Exclusion.NOT_PROCEDURE and all_complemented and _is_bare_heading(text):
        return ExclusionDecision(Exclusion.NOT_PROCEDURE, "a heading on its own (【仕上げ】, 下準備): a heading")
    if reason in (None, Exclusion.NO_COOKING, Exclusion.COMMENT) and all_complemented and \
            _PAGE_POINTER.search(text):
        return ExclusionDecision(Exclusion.REFERENCE, "points to a page (→P.23), no action (spec 3a rule 16)")
    if reason in (None, Exclusion.NO_COOKING, Exclusion.COMMENT) and _asks_to_say(morphemes) and \
            not _carries_a_task(result.tasks, _predicate_head(morphemes)):
        return ExclusionDecision(Exclusion.NO_COOKING, "asks the reader to say something (「次」と言ってください): an act, no cooking")
    if reason in (None, Exclusion.NO_COOKING) and _asks(morphemes) and _works_an_appliance(morphemes):
        return ExclusionDecision(Exclusion.NO_COOKING, "offers to work an appliance (タイマーをセットしますか？): no cooking motion")
    if reason in (None, Exclusion.NO_COOKING, Exclusion.CONDITIONAL) and _asks(morphemes) and \
            not _invites_to_act(morphemes, result):
        return ExclusionDecision(Exclusion.COMMENT, "a question to the reader (〜のか, 〜ませんか)")
    if reason in (None, Exclusion.NO_COOKING) and all_complemented and \
            text.rstrip(" 　").endswith(("？", "?")):
        return ExclusionDecision(Exclusion.COMMENT, "a question to the reader with no verb (卵はとろとろ派？)")
    if reason in (None, Exclusion.NO_COOKING, Exclusion.COMMENT) and _permits_an_option(text, morphemes, result, matches):
        return ExclusionDecision(Exclusion.CONDITIONAL, "an operation or a substitute permitted (〜てもよい, 〜でもOK): optional")
    if reason in (None, Exclusion.NO_COOKING) and _forbids(morphemes, result):
        return ExclusionDecision(Exclusion.COMMENT, "forbids the act it names (〜は禁物, 〜のは厳禁): a warning")
    if reason in (None, Exclusion.NO_COOKING) and _forbids_after_a_condition(morphemes, result):
        return ExclusionDecision(Exclusion.COMMENT, "forbids the act before 〜たら/〜ては (〜たらあかん, 〜ちゃダメ): a warning")
    if reason is None and _tells_what_is_done(morphemes, result):
        return ExclusionDecision(Exclusion.COMMENT, "says an operation is already done (カット済みです): information")
    if reason is None and result.tasks and _works_an_appliance(morphemes):
        return ExclusionDecision(Exclusion.NO_COOKING, "works an appliance (取り付ける, セットする, 押す): no cooking motion")
    if reason in (Exclusion.NO_COOKING, Exclusion.COMMENT) and not result.tasks and _sets_an_appliance(morphemes):
        return ExclusionDecision(Exclusion.NO_COOKING, "sets an appliance (タイマーを15分にセットしました): no cooking motion")
    if reason in (None, Exclusion.NO_COOKING) and _nominal_predicate(morphemes, result):
        return ExclusionDecision(Exclusion.COMMENT, "a statement with a noun predicate after its subject (〜くらいがベスト)")
    if reason is Exclusion.REFERENCE and any(p in text for p in shapes.helpful) and \
            not any(p in text for p in shapes.pointers) and "http" not in text:
        return ExclusionDecision(Exclusion.COMMENT, "a wish that the text helps (参考になれば幸いです), no pointer")
    if reason in (None, Exclusion.CONDITIONAL) and _supposes_the_writer(morphemes):
        return ExclusionDecision(Exclusion.COMMENT, "the writer's own case (私なら…), an opinion")
    if reason is Exclusion.REFERENCE and any(p in text for p in shapes.byline):
        return ExclusionDecision(Exclusion.COMMENT, "a byline, a credit (spec 3a rule 16)")
    if reason is not Exclusion.COMMENT and text.lstrip().startswith(_shapes().bracketed_tips):
        return ExclusionDecision(Exclusion.COMMENT, "a tips line under a bracketed label (【ポイント】)")
    if reason is not Exclusion.COMMENT and text.lstrip().startswith(_shapes().reader_labels):
        return ExclusionDecision(Exclusion.COMMENT, "a reader's comment or its reply (コメント：…)")
    if reason is not Exclusion.COMMENT and shapes.marked_tips.match(text):
        return ExclusionDecision(Exclusion.COMMENT, "a tips line under a decorated label (★ポイント★)")
    if reason in (None, Exclusion.NO_COOKING) and _is_information_line(text, morphemes, result, matches):
        return ExclusionDecision(Exclusion.COMMENT, "an information line under a label (使う道具：…), no action")
    if reason in (None, Exclusion.NO_COOKING, Exclusion.CONDITIONAL, Exclusion.COMMENT) and \
            all_complemented and _offers_a_variant_to_some(text, morphemes):
        return ExclusionDecision(Exclusion.CONDITIONAL, "a variant for some readers (〜アレルギーの方は、…に代えて)")
    if reason in (None, Exclusion.NO_COOKING, Exclusion.CONDITIONAL) and any(p in text for p in shapes.information) \
            and all_complemented:
        return ExclusionDecision(Exclusion.COMMENT, "an allergy, nutrition or cost note (アレルギー, kcal), no action")
    if reason in (None, Exclusion.NO_COOKING) and any(p in text for p in shapes.after_meal):
        return ExclusionDecision(Exclusion.COMMENT, "care or advice after the meal (食べ終わった鍋は…), after the fact")
    if reason in (None, Exclusion.NO_COOKING, Exclusion.COMMENT, Exclusion.CONDITIONAL) and \
            not text.lstrip().startswith("「") and _tests_a_state(morphemes, result, matches):  # 「…」: quoted words
        return ExclusionDecision(Exclusion.NO_COOKING, "a check of the state (竹串を刺して…出れば適温です), as tasting")
    if reason is Exclusion.CONDITIONAL and result.tasks and not _tops_up_a_shortage(morphemes, result) and \
            _conditional_only_by_a_shortage(text, morphemes):
        return ExclusionDecision(None, "")  # 煮汁が少なくなったら火を止める: a temporal clause (spec section 2)
    if reason is None and _names_or_reports(morphemes) and not _carries_a_task(result.tasks, _predicate_head(morphemes)):
        return ExclusionDecision(Exclusion.COMMENT, "names or reports what is said (この切り方を「…」と言います)")
    if reason is None and _invites_to_eat_with(morphemes, result):
        return ExclusionDecision(Exclusion.COMMENT, "invites the reader to eat it with a food (〜と一緒にどうぞ): serving")
    if reason is Exclusion.CONDITIONAL and result.tasks and _conditional_only_by_a_connective(morphemes):
        return ExclusionDecision(None, "")  # ほんなら、ひっくり返そか: 'well then', no condition (spec section 2)
    if reason is None and _suggests_a_use(text, result):
        return ExclusionDecision(Exclusion.COMMENT, "suggests another use of the dish (お弁当にも入れてね), no food acted on")
    if reason is None:
        if not result.tasks:
            return decision
        if _tops_up_a_shortage(morphemes, result):
            return ExclusionDecision(Exclusion.CONDITIONAL, "tops up if something runs out (〜がなくなったら足す)")
        if _excess_judged(morphemes, result):
            return ExclusionDecision(Exclusion.CONDITIONAL, "a remedy if there is too much (〜すぎたら…)")
        if _is_an_account(morphemes, result):
            return ExclusionDecision(Exclusion.COMMENT, "the writer's account (今回は…しました), no instruction")
        if _tells_of_the_writer(morphemes, result):
            return ExclusionDecision(Exclusion.COMMENT, "what the writer does (私は…しちゃいます): a habit, no instruction")
        asked = _embedded_question_end(morphemes)
        if asked >= 0 and all(t.verb is not None and t.verb.start < asked for t in result.tasks):
            return refine_exclusion(text, morphemes, dataclasses.replace(result, tasks=()), ExclusionDecision(
                Exclusion.NO_COOKING, "every action lies in an embedded question (〜かどうかは…), none instructed"),
                matches)
        if any(word in text for word in _shapes().cleanup) and \
                not any(c.type in _FOOD_TYPES for t in result.tasks for c in t.codes):
            return ExclusionDecision(Exclusion.NO_COOKING, "cleaning the cook's hands or tools, no food acted on")
        final_reason = _final_reason_start(morphemes)
        if final_reason >= 0:  # …固まってしまうけんね explains; …20分ほど煮るけん。 instructs (its verb is a task)
            predicate = _predicate_start(morphemes, final_reason)
            if all(t.verb is None or t.verb.start != predicate for t in result.tasks):
                return ExclusionDecision(Exclusion.COMMENT, "ends on a reason: it explains the step, no instruction")
            return decision
        last_reason = _last_reason_end(morphemes)
        if last_reason >= 0 and all(t.verb is not None and t.verb.start < last_reason for t in result.tasks):
            return ExclusionDecision(Exclusion.COMMENT, "every action lies in a reason clause")
        concession = _last_concession_end(morphemes)
        if concession >= 0 and all(t.verb is not None and t.verb.start < concession for t in result.tasks):
            return ExclusionDecision(Exclusion.COMMENT, "every action lies before 〜ても: an alternative remarked on")
        if _past_statement(morphemes):
            return ExclusionDecision(Exclusion.COMMENT, "the author's account: a noun or adjective in the past (〜でした)")
        tip = min((text.find(p) for p in shapes.tips_as_topic if p in text), default=-1)
        head = _predicate_head(morphemes)
        tip_is_the_topic = head is not None and not _carries_a_task(result.tasks, head)
        if tip >= 0 and tip_is_the_topic and all(t.verb is None or t.verb.start > tip or "、" not in text[t.verb.start:tip]
                            for t in result.tasks):  # ふわふわに焼くコツは…: the relative clause of the topic
            return ExclusionDecision(Exclusion.COMMENT, "a tip named as the topic (〜のコツは…)")
        judged = _judgement_end(morphemes)
        if judged < 0:
            judged = _selection_end(morphemes, matches)  # 大きいものは半分に切る: as 大きければ
        if judged >= 0 and all(t.verb is None or judged <= t.verb.start < _clause_end(morphemes, judged)
                               for t in result.tasks):
            return ExclusionDecision(Exclusion.CONDITIONAL, "every action follows a judgement of a state (〜かったら, 〜ければ)")
        if head is not None and _carries_a_task(result.tasks, head) and _is_potential(morphemes, head):
            return ExclusionDecision(Exclusion.COMMENT, "a possibility stated (〜られます), no instruction")
        if _describes_an_act(morphemes, result):
            return ExclusionDecision(Exclusion.COMMENT, "describes an act named by a relative clause (塩を振るタイミングが…)")
        if _chooses_what_to_use(morphemes, result):
            return ExclusionDecision(Exclusion.COMMENT, "says which food or tool to use (〜ものを使う), no action")
        if _advises_on_an_operation(morphemes, result):
            return ExclusionDecision(Exclusion.COMMENT, "advice on an operation instructed before (〜した状態で行う)")
        if _explains_a_consequence(morphemes, result):
            return ExclusionDecision(Exclusion.COMMENT, "a consequence explained (〜と/〜ば, then no operation)")
        if _tells_a_result(morphemes, result):
            return ExclusionDecision(Exclusion.COMMENT, "a result told after 〜たら (〜たら…になる), no instruction")
        if _evaluates_an_operation_named(morphemes, result):
            return ExclusionDecision(Exclusion.COMMENT, "an operation named as the topic and evaluated (〜の皮むきは…です)")
        if _eats_what_its_clauses_describe(morphemes, result):
            return ExclusionDecision(Exclusion.COMMENT, "tells the reader to eat the food its clauses describe")
        return decision
    if result.tasks:
        if reason is Exclusion.CONDITIONAL and _past_statement(morphemes):
            return ExclusionDecision(Exclusion.COMMENT, "the author's account: a noun or adjective in the past (〜でした)")
        return decision
    head = _predicate_head(morphemes)
    if reason is Exclusion.NO_COOKING and _reminds_of_safety(morphemes):
        return ExclusionDecision(Exclusion.COMMENT, "a safety reminder or an adult's help (大人と一緒に, 約束), no operation")
    if reason is Exclusion.NO_COOKING and _states_to_the_reader(morphemes):
        return ExclusionDecision(Exclusion.COMMENT, "a statement to the reader ending on a verb and よ, no operation")
    if reason in (Exclusion.NO_COOKING, Exclusion.CONDITIONAL) and head is not None and head.key in shapes.adjust:
        return ExclusionDecision(Exclusion.COMMENT, "changes an amount to taste: a remark on the quantities")
    if reason in (Exclusion.NO_COOKING, Exclusion.CONDITIONAL) and head is not None and head.key in shapes.eating:
        return ExclusionDecision(Exclusion.COMMENT, "tells the reader to eat: a serving suggestion")
    if reason is Exclusion.NO_COOKING and head is not None and _spelled(morphemes, head) & shapes.address:
        return ExclusionDecision(Exclusion.COMMENT, "asks something of the reader (教えてね, ご注意ください), no cooking")
    if reason is Exclusion.NO_COOKING and head is not None and _spelled(morphemes, head) & shapes.uses:
        return ExclusionDecision(Exclusion.COMMENT, "says which food or tool to use (〜を用いる), no action")
    if reason is Exclusion.NO_COOKING and head is not None and _spelled(morphemes, head) & shapes.makes:
        return ExclusionDecision(Exclusion.COMMENT, "says when or how to make the dish or a part (〜直前に作る)")
    if reason is Exclusion.NO_COOKING and any(p in text for p in shapes.hearsay + shapes.depends):
        return ExclusionDecision(Exclusion.COMMENT, "what is said, or what varies (〜と言われます, 〜によって), no action")
    if reason is Exclusion.NO_COOKING and any(p in text for p in shapes.tips_as_topic):
        return ExclusionDecision(Exclusion.COMMENT, "a tip named as the topic (〜のコツは…)")
    if reason is Exclusion.NO_COOKING and any(
            morphemes[i - 1].pos1 == "名詞" and morphemes[i].pos2 == "格助詞" and
            morphemes[i].surface + morphemes[i + 1].surface in shapes.alternatives for i in range(1, len(morphemes) - 1)):
        return ExclusionDecision(Exclusion.COMMENT, "an alternative remarked on (〜でも…), no action")
    if reason in (Exclusion.NO_COOKING, Exclusion.CONDITIONAL) and any(p in text for p in shapes.leftovers):
        return ExclusionDecision(Exclusion.COMMENT, "advice on what is left, after the fact (残ったら…, 残りは…)")
    if reason is Exclusion.NO_COOKING and head is not None and _spelled(morphemes, head) & shapes.repeats:
        return ExclusionDecision(Exclusion.COMMENT, "repeats the steps before (これを繰り返す), no new action")
    if reason is Exclusion.NO_COOKING and _nominal_statement(morphemes):
        return ExclusionDecision(Exclusion.COMMENT, "a statement with a noun predicate (〜のが基本)")
    if reason is Exclusion.COMMENT and result.conditional and _offers_an_option_to_eat_with(text, morphemes, matches):
        return ExclusionDecision(Exclusion.CONDITIONAL, "an optional action, then an invitation to eat (お好みで…のせて食べてみて)")
    if reason is Exclusion.COMMENT and not result.had_verbs and any(m.surface in shapes.serving for m in morphemes) and \
            any(p in text for p in shapes.options) and any(m.code.type in _FOOD_TYPES for m in matches):
        return ExclusionDecision(Exclusion.CONDITIONAL, "a named food offered as an option (〜はお好みでどうぞ)")
    if reason is Exclusion.CONDITIONAL and _evaluates_an_alternative(morphemes):  # (no task: see above)
        return ExclusionDecision(Exclusion.COMMENT, "evaluates an option, no operation (お好みの…でアレンジしても楽しい)")
    if reason is Exclusion.CONDITIONAL and _framed_by_an_act(morphemes):
        return ExclusionDecision(Exclusion.COMMENT, "advice on doing an act (〜するときは), no option judged")
    if (reason is Exclusion.NO_COOKING or reason is Exclusion.COMMENT and not result.commentary) and \
            any(word in text for word in shapes.tasting):  # 〜味をみながら加減するとよいでしょう stays a remark
        return ExclusionDecision(Exclusion.NO_COOKING, "tasting on its own (spec 3a rule 8)")
    if reason is Exclusion.NO_COOKING and any(m.pos1 == "動詞" and m.key in shapes.eating for m in morphemes):
        return ExclusionDecision(Exclusion.COMMENT, "advice on eating (食べないで, 食べさせる前に), no cooking operation")
    if reason in (Exclusion.NO_COOKING, Exclusion.CONDITIONAL) and _approves_a_state(morphemes):
        return ExclusionDecision(Exclusion.COMMENT, "approves a state to look for (〜があればOK), no action")
    if reason is Exclusion.NO_COOKING and _remedies_a_shortage(morphemes):
        return ExclusionDecision(Exclusion.CONDITIONAL, "a top-up if something runs out (〜が減ったら差し水をする)")
    if reason is Exclusion.NO_COOKING and _asks_to_act_on_an_event(morphemes):
        return ExclusionDecision(Exclusion.CONDITIONAL, "asks to act if something is seen (〜たら、…待て), no operation")
    if reason is Exclusion.NO_COOKING and has_japanese(text):
        if _last_reason_end(morphemes) >= 0:
            return ExclusionDecision(Exclusion.COMMENT, "gives a reason, no cooking operation")
        for shape, note in _NO_ACTION_STATEMENTS:  # in this order
            if shape(morphemes):
                return ExclusionDecision(Exclusion.COMMENT, note)
        if any(word in text for word in shapes.warnings):
            return ExclusionDecision(Exclusion.COMMENT, "a warning (〜ないように), no cooking operation")
        if _only_negated_or_manner_verbs(morphemes):
            return ExclusionDecision(Exclusion.COMMENT, "advice on how, every verb negated or a manner (〜ないで、〜ように)")
    return decision


def _content_end(morphemes: tuple[Morpheme, ...]) -> int:
    """The number of tokens before the closing marks and emoji at the sentence's end."""
    end = len(morphemes)
    while end > 0 and morphemes[end - 1].pos1 in _SYMBOLS:
        end -= 1
    return end


def _is_statement(morphemes: tuple[Morpheme, ...]) -> bool:
    """A predicate that is no verb, before at least one final particle or copula (…がいちばんよ, …目安じゃね)."""
    finals = _shapes().finals
    end = _content_end(morphemes)
    stripped = 0
    while end > 0 and morphemes[end - 1].surface in finals and \
            (morphemes[end - 1].pos1 in ("助詞", "助動詞") or morphemes[end - 1].surface == "ねえ"):
        end -= 1
        stripped += 1
    if not stripped or end == 0:
        return False
    last = morphemes[end - 1]
    if last.pos1 == "助詞":
        return last.pos2 not in _NOT_STATEMENT_PARTICLES  # 〜んよ (準体助詞), 〜までね (副助詞)
    return last.pos1 in _STATEMENT_POS


def _predicate_end(morphemes: tuple[Morpheme, ...]) -> int:
    """The number of tokens before the final particles (remark_shapes.tsv final; …けんね, …よったわ) and the closing
    marks at the sentence's end."""
    finals = _shapes().finals
    end = _content_end(morphemes)
    while end > 0 and morphemes[end - 1].surface in finals and morphemes[end - 1].pos2 == "終助詞":
        end -= 1
    return end


def _ends_in_the_past(morphemes: tuple[Morpheme, ...]) -> bool:
    """The sentence's predicate is past tense (…よう作りよった, …便利になったわ): the author's account."""
    end = _predicate_end(morphemes)
    return end > 0 and morphemes[end - 1].pos1 == "助動詞" and morphemes[end - 1].lemma == "た"


def _describes_a_subject(morphemes: tuple[Morpheme, ...]) -> bool:
    """The last clause ends on a verb whose subject is marked が and that has no を-object, and no action (a
    て-form verb) comes before it: a description of what happens (仕上がりが全然違います, 味が決まります), not an
    instruction to the cook (濃さを確かめます) nor a check (指で押して、火が通っとるよ); a て-form verb with its own
    subject (米粉が水分を吸って、…) is no action of the cook's."""
    end = _content_end(morphemes)
    if end == 0 or morphemes[end - 1].pos1 not in ("動詞", "助動詞", "助詞"):
        return False
    start = max((i + 1 for i in range(end) if morphemes[i].surface in ("、", ",")), default=0)
    clause = morphemes[start:end]
    if any(m.pos1 in ("名詞", "代名詞") for m in clause[-1:]):
        return False
    particles = [m.surface for m in clause if m.pos1 == "助詞" and m.pos2 == "格助詞"]
    acted = any(morphemes[i].pos1 == "動詞" and morphemes[i + 1].surface in ("て", "で") and
                morphemes[i + 1].pos2 == "接続助詞" and not _is_degree(morphemes, i) and
                not _has_own_subject(morphemes, i)
                for i in range(start - 1))  # 指で押して、…通っとるよ: a check; 温度が高すぎて、…: a degree
    return "が" in particles and "を" not in particles and not acted


def _has_own_subject(morphemes: tuple[Morpheme, ...], index: int) -> bool:
    """The clause that ends on the verb at ``index`` (from the comma before it) has its own subject marked が: what
    it tells is that subject's doing, not the cook's (「米粉が水分を吸って、生地がもったりします」)."""
    start = max((i + 1 for i in range(index) if morphemes[i].surface in ("、", ",")), default=0)
    return any(m.surface == "が" and m.pos2 == "格助詞" for m in morphemes[start:index])


def _reason_spans(morphemes: tuple[Morpheme, ...]):
    """(first token, end token) of each reason connective (ので, から, けん)."""
    return _spans(morphemes, _shapes().reasons)


_BY_FIRST_CHARACTER: dict[int, tuple] = {}  # id(patterns) -> (patterns, the index): the tuple is held, so its id stays


def _patterns_by_first_character(patterns: tuple[str, ...]) -> tuple[dict[str, tuple[str, ...]], tuple[str, ...]]:
    """(first character -> the patterns beginning with it and the empty ones, in their order; the empty ones), made
    once per table (a pure function of the tuple, keyed by its identity)."""
    found = _BY_FIRST_CHARACTER.get(id(patterns))
    if found is None or found[0] is not patterns:
        empty = tuple(p for p in patterns if not p)
        index = {ch: tuple(p for p in patterns if not p or p[0] == ch) for ch in {p[0] for p in patterns if p}}
        if len(_BY_FIRST_CHARACTER) >= 256:
            _BY_FIRST_CHARACTER.clear()
        found = _BY_FIRST_CHARACTER[id(patterns)] = (patterns, (index, empty))
    return found[1]


def _spans(morphemes: tuple[Morpheme, ...], patterns: tuple[str, ...]):
    """(first token, end token) of each run of whole particle or auxiliary tokens spelling one of ``patterns``
    (longest first), none of them a case particle (炒めてから: から is 'after', no reason)."""
    by_first, unwritten = _patterns_by_first_character(patterns)
    for i, first in enumerate(morphemes):
        if first.pos1 not in ("助詞", "助動詞"):
            continue
        surface = first.surface
        # (only the patterns that begin with the token's first character, in their order, can pass the test below)
        for pattern in by_first.get(surface[0], unwritten) if surface else patterns:
            if pattern and not pattern.startswith(first.surface):
                continue  # a run read from here begins with this token's surface: it cannot spell the pattern
            joined, k = "", i
            while k < len(morphemes) and len(joined) < len(pattern):
                joined += morphemes[k].surface
                k += 1
            if joined == pattern and all(m.pos2 != "格助詞" and m.pos1 in ("助詞", "助動詞")
                                         for m in morphemes[i:k]):
                yield i, k
                break


def _last_reason_end(morphemes: tuple[Morpheme, ...]) -> int:
    """The character offset where the last reason clause ends, or -1."""
    ends = [morphemes[k - 1].end for _, k in _reason_spans(morphemes)]
    return max(ends, default=-1)


def _last_concession_end(morphemes: tuple[Morpheme, ...]) -> int:
    """The character offset after the last concession 〜ても/〜でも after a verb (remark_shapes.tsv) that another
    verb follows (…その上でやっても形がきれいにまとまるよ), or -1."""
    last = -1
    for i, k in _spans(morphemes, _shapes().concessions):
        if i > 0 and morphemes[i - 1].pos1 in ("動詞", "助動詞") and any(m.pos1 == "動詞" for m in morphemes[k:]):
            last = morphemes[k - 1].end
    return last


def _final_reason_start(morphemes: tuple[Morpheme, ...]) -> int:
    """The token index where a reason connective starts that ends the sentence (then only final particles:
    …固まってしまうけんね), or -1."""
    end = _predicate_end(morphemes)
    return next((i for i, k in _reason_spans(morphemes) if k == end and end > 0), -1)


def _predicate_start(morphemes: tuple[Morpheme, ...], before: int) -> int:
    """The character offset of the verb that the auxiliaries and bound verbs before token ``before`` hang on
    (固まっ|て|しまう|けん: 固まっ)."""
    k = before - 1
    while k > 0 and (morphemes[k].pos1 == "助動詞" or morphemes[k].pos2 in ("接続助詞", "非自立可能") and
                     morphemes[k - 1].pos1 in ("動詞", "助詞", "助動詞")):
        k -= 1
    return morphemes[k].start if k >= 0 else -1


def _framed_by_an_act(morphemes: tuple[Morpheme, ...]) -> bool:
    """The sentence's first clause is 「<verb>とき/時/際は」: advice on doing that act."""
    advice = _shapes().advice
    for i in range(1, len(morphemes) - 1):
        if morphemes[i].surface in advice and morphemes[i].pos1 == "名詞" and morphemes[i + 1].surface == "は":
            before = morphemes[i - 1]
            if before.pos1 == "助動詞" and before.lemma == "た" and i >= 2:
                before = morphemes[i - 2]
            return before.pos1 == "動詞"
        if morphemes[i].surface in ("、", ","):
            return False
    return False


def _predicate_head(morphemes: tuple[Morpheme, ...]) -> Morpheme | None:
    """The word the sentence's predicate hangs on: the last verb before auxiliaries, 〜て, bound verbs after 〜て
    (ください, いる) and final particles; for a verbal noun with する (調整してください), the noun."""
    k = _predicate_end(morphemes) - 1
    while k >= 0:
        m = morphemes[k]
        bound = m.pos1 == "動詞" and m.pos2 == "非自立可能" and k > 0 and \
            (morphemes[k - 1].surface in ("て", "で") and morphemes[k - 1].pos2 == "接続助詞" or m.key == "下さる")
        if m.pos1 in ("助動詞", "接頭辞") or m.pos1 == "助詞" and m.pos2 in ("接続助詞", "終助詞") or bound:
            k -= 1
            continue
        break
    if k < 0:
        return None
    if morphemes[k].key == "為る" and k > 0 and (morphemes[k - 1].pos1 == "名詞" or
                                                 k > 1 and morphemes[k - 2].pos1 == "接頭辞"):
        return morphemes[k - 1]  # 調整します; お願いします (お + a verb's stem + する)
    return morphemes[k]


def _judgement_end(morphemes: tuple[Morpheme, ...]) -> int:
    """The character offset after the first conditional form of an adjective or of ない/たい (かたかったら,
    薄ければ, 通らなければ, 辛くしたければ, 固いなら; remark_shapes.tsv judgement), or -1; 〜なければならない
    (obligation) is no condition."""
    shapes = _shapes()
    for i in range(len(morphemes) - 1):
        m, following = morphemes[i], morphemes[i + 1]
        if not (m.pos1 == "形容詞" or m.pos1 == "助動詞" and m.lemma in ("ない", "たい", "ぬ")):
            continue
        if following.surface not in shapes.judgement:
            continue
        if following.surface == "ば" and not (following.pos2 == "接続助詞" and m.conj_form.startswith("仮定形")):
            continue
        if following.surface != "ば" and following.pos1 != "助動詞":
            continue
        after = morphemes[i + 2] if i + 2 < len(morphemes) else None
        if after is not None and any(after.surface.startswith(p) for p in shapes.obligation):
            continue
        return following.end
    return -1


def _selection_end(morphemes: tuple[Morpheme, ...], matches: tuple[CodeMatch, ...] = ()) -> int:
    """The character offset after a selection of the foods by their state, an adjective or a negated verb before
    the formal noun もの or の and the topic は (remark_shapes.tsv selection: 大きいものは, 火が通っていないものは,
    大きいのは), or before a food named by its code (``matches``) and は (session 12: 口が開かないあさりは), or -1: what
    follows is done to some foods only, as after 大きければ (rule 8)."""
    selections = _shapes().selections
    for i in range(len(morphemes) - 2):
        m, noun, topic = morphemes[i], morphemes[i + 1], morphemes[i + 2]
        if not (m.pos1 == "形容詞" or m.pos1 == "助動詞" and m.lemma in ("ない", "ぬ")):
            continue
        if noun.surface in selections and noun.pos1 in ("名詞", "助詞") and topic.surface == "は" and \
                topic.pos1 == "助詞" and m.end == noun.start:
            return topic.end
        clause_start = max((k + 1 for k in range(i) if morphemes[k].surface in ("、", ",")), default=0)
        if m.pos1 == "助動詞" and m.end == noun.start and \
                not any(x.surface == "を" and x.pos2 == "格助詞" for x in morphemes[clause_start:i]):
            # a negated state only (口が開かない, 火の通らない); 皮をむかないじゃがいもは is the cook's choice
            food = next((c for c in matches if c.code.type in _FOOD_TYPES and c.first == i + 1 and
                         c.last < len(morphemes) and morphemes[c.last].surface == "は"), None)
            if food is not None:
                return morphemes[food.last].end
    return -1


def _clause_end(morphemes: tuple[Morpheme, ...], start: int) -> int:
    """The character offset of the first comma after the first verb from ``start`` on (the judged clause:
    豚肉は大きければ一口大に切り、塩をふる judges the cut only), or past the sentence's end."""
    verb_seen = False
    for m in morphemes:
        if m.start < start:
            continue
        if m.pos1 == "動詞":
            verb_seen = True
        elif verb_seen and m.surface in ("、", ","):
            return m.start
    return morphemes[-1].end + 1 if morphemes else start


def _past_statement(morphemes: tuple[Morpheme, ...]) -> bool:
    """The predicate is a noun or adjective in the past (…大失敗でした, …固かった): an account, not an instruction."""
    end = _predicate_end(morphemes)
    if end >= 2 and morphemes[end - 1].surface in ("です",) and morphemes[end - 2].lemma == "た":
        end -= 1  # 美味しかったです
    if end < 2 or morphemes[end - 1].pos1 != "助動詞" or morphemes[end - 1].lemma != "た":
        return False
    before = morphemes[end - 2]
    return before.pos1 == "形容詞" or before.pos1 == "助動詞" and before.lemma in ("です", "だ")


def _explains_a_consequence(morphemes: tuple[Morpheme, ...], result: SentenceTasks) -> bool:
    """A hypothetical clause (〜と, 〜ば after a verb) and then a predicate verb that is no task, with no を-object
    after the clause and no request at the end (remark_shapes.tsv consequence): 「よく冷やしてから切ると、きれいに
    切れます」, 「固めに握っとくと、焼いてる途中で崩れへんよ」; an option's ば (あれば, なければ; conditionals.tsv) opens
    no consequence (「…解凍し、背ワタがあれば取る」: an optional clause in a sentence with another action, rule 8), and
    a completion word as the predicate (出来上がり, which UniDic reads as a verb) names the end of the operations before
    it (「ねぎを散らして、香りが立てば出来上がり」: kept, the spec's 完成 with an action)."""
    end = _content_end(morphemes)
    connective = -1
    for i in range(1, end):
        m, before = morphemes[i], morphemes[i - 1]
        if m.pos2 == "接続助詞" and (m.surface == "と" and before.pos1 in ("動詞", "助動詞") and
                                     before.surface not in ("て", "で", "た", "だ") or
                                     m.surface == "ば" and before.conj_form.startswith("仮定形") and
                                     before.surface + m.surface not in _shapes().options):
            connective = i  # 背ワタがあれば取る: あれば is an option (conditionals.tsv framing), no consequence
    if connective < 0:
        return False
    if any(m.surface == "を" and m.pos2 == "格助詞" for m in morphemes[connective + 1:end]):
        return False
    ending = "".join(m.surface for m in morphemes[connective + 1:end])
    if ending.endswith(_shapes().requests):
        return False
    head = _predicate_head(morphemes)
    if head is None or head.pos1 != "動詞" or head.start < morphemes[connective].end or \
            head.surface in _completion_words():  # …汁気がなくなれば出来上がり: an operation, then its completion
        return False
    return not _carries_a_task(result.tasks, head)


def _tests_a_state(morphemes: tuple[Morpheme, ...], result: SentenceTasks,
                   matches: tuple[CodeMatch, ...] = ()) -> bool:
    """A check of the food's state (rule 8, as tasting): a probe put in, in a て-clause with a を-object (竹串を刺して,
    菜箸の先に卵液をつけて), then what is seen under a conditional form with its own subject (音がすれば, 汁が出てきたら,
    何もついてこなければ) or in a clause of degree before が (浮いてくるくらいが; exclusion_predicates.tsv degree), then a
    noun that names the state found, with no verb after it (適温です, 170℃くらいの合図, 蒸し上がりです, 目安です; a verb's
    stem fused into it, 揚げ|頃, gives no task of its own).  A completion noun there (焼き上がり, できあがり) names the
    state the probe finds, not the dish: the check is no-cooking, not not-procedure (session 14).  With no task at
    all, the probe may name its tool (a T code, ``matches``) with で instead (「…止めて、竹串で刺して生地がつかなければ
    OK」; 指で押して names no tool: a state approved, a comment); a task in a clause before the probe's
    (「ふたをして2分焼き、竹串を刺して…焼き上がりです」), or, before a completion word, a task in the probe's clause
    that puts in no tool or acts on a food (「卵を回し入れて、全体が固まれば完成です」, 「ふたを取って、…なくなれば出来上が
    り」: an operation, then its completion), is an action: kept."""
    end = _predicate_end(morphemes)
    while end > 0 and morphemes[end - 1].pos1 == "助動詞" and morphemes[end - 1].lemma in ("です", "だ"):
        end -= 1  # the copula
    if end == 0 or not (morphemes[end - 1].pos1 == "名詞" or _is_nominal_stem(morphemes[end - 1])):
        return False
    fused = end - 2 if end > 1 and morphemes[end - 2].pos1 == "動詞" and \
        morphemes[end - 2].end == morphemes[end - 1].start and morphemes[end - 2].conj_form.startswith("連用形") else -1
    seen = -1
    by_degree = False
    degrees = _predicate_kinds().degree
    for i in range(1, end):
        m, before = morphemes[i], morphemes[i - 1]
        if before.pos1 in ("動詞", "助動詞") and _is_conditional_ending(m):
            seen, by_degree = i, False
        elif before.pos1 in ("動詞", "助動詞") and m.surface in degrees and i + 1 < end and \
                morphemes[i + 1].surface == "が" and morphemes[i + 1].pos2 == "格助詞":
            seen, by_degree = i, True  # …浮いてくるくらいが目安: the state to look for, as a degree
    if seen < 0 or any(m.pos1 == "動詞" for k, m in enumerate(morphemes[seen + 1:end - 1], seen + 1) if k != fused):
        return False
    start = max((i for i in range(seen) if morphemes[i].surface in ("て", "で") and
                 morphemes[i].pos2 == "接続助詞" and morphemes[i + 1].pos2 != "非自立可能" and
                 morphemes[i + 1].surface not in ("も", "は")),
                default=-1)  # 出てきたら: the て of an auxiliary verb is no clause's end; 逆さにしても: a concession
    if start < 0 or not any(morphemes[i].pos1 == "動詞" for i in range(start)) or \
            not any(m.surface == "を" and m.pos2 == "格助詞" or
                    not result.tasks and m.surface == "で" and m.pos2 == "格助詞" and
                    any(c.code.type is CodeType.T and c.last == i for c in matches)
                    for i, m in enumerate(morphemes[:start])):
        return False  # 白っぽくなって、…出たらOK: a state seen, no probe put in; 竹串で刺して: the probe as a tool
    if not by_degree and not any(m.surface == "が" and m.pos2 == "格助詞" or m.surface == "も" and before.surface == "何"
                                 for before, m in zip(morphemes[start:seen], morphemes[start + 1:seen])):
        return False  # 汁が出れば, 何もついてこなければ: what is seen has its own subject
    probe_from = max((m.end for m in morphemes[:start] if m.surface in ("、", ",")), default=0)
    completion = morphemes[end - 1].surface in _completion_words()  # …焼き上がり, …完成です
    return all(t.verb is not None and (probe_from <= t.verb.start < morphemes[start].start and
                                       (not completion or _puts_in_a_probe(t)) or
                                       fused >= 0 and t.verb.start == morphemes[fused].start)
               for t in result.tasks)  # 卵を回し入れて、…固まれば完成です: kept; 菜箸の先に卵液をつけて…適温です: a check


def _puts_in_a_probe(task) -> bool:
    """A task that puts a tool in and acts on no food (菜箸を入れて: an add of T:菜箸 only): before a completion word
    (…出れば焼き上がり) the clause is a probe; a task on a food (卵を回し入れて) or with no tool (ふたを取って) is an
    operation whose completion the sentence names."""
    return any(c.type is CodeType.T for c in task.codes) and not any(c.type in _FOOD_TYPES for c in task.codes)


@functools.lru_cache(maxsize=1)
def _completion_words() -> frozenset[str]:
    """The words that name the dish's completion at a sentence's end (not_procedure.tsv end: 完成, 焼き上がり)."""
    return frozenset(default_phrases()["not_procedure"].patterns("end"))


def _is_nominal_stem(m: Morpheme) -> bool:
    """A verb's 連用形 that ends the sentence with nothing after it is used as a noun (…なければ出来上がり。: UniDic
    reads 出来上がり as the verb 出来上がる)."""
    return m.pos1 == "動詞" and m.conj_form == "連用形-一般"


def _is_conditional_ending(m: Morpheme) -> bool:
    """The ending that makes a verb conditional: the particle ば (すれば) or the auxiliary たら (出たら)."""
    return m.surface == "ば" and m.pos2 == "接続助詞" or m.surface == "たら" and m.pos1 == "助動詞"


def _tops_up_a_shortage(morphemes: tuple[Morpheme, ...], result: SentenceTasks) -> bool:
    """Every task adds more (足す; remark_shapes.tsv topup) after a conditional form of a verb of running out
    (〜がなくなったら; shortage): a remedy that hangs on what is seen, not a step that always comes."""
    shapes = _shapes()
    ends = _shortage_ends(morphemes)
    return bool(ends) and all(t.verb is not None and t.verb.start >= ends[0] and
                              any(m.lemma in shapes.topups for m in morphemes if m.start == t.verb.start)
                              for t in result.tasks)


def _shortage_ends(morphemes: tuple[Morpheme, ...]) -> list[int]:
    """The character offsets after each conditional ending (たら, ば) whose clause ends on running out
    (remark_shapes.tsv shortage: 〜がなくなったら, 〜が少なくなったら, 〜が減ってきたら)."""
    shortages = _shapes().shortages
    ends, text = [], ""
    for m, following in zip(morphemes, morphemes[1:]):
        text += m.surface
        if m.pos1 in ("動詞", "助動詞") and _is_conditional_ending(following) and text.endswith(shortages):
            ends.append(following.end)
    return ends


def _conditional_only_by_a_shortage(text: str, morphemes: tuple[Morpheme, ...]) -> bool:
    """Every condition the sentence names (conditionals.tsv rows, and あれば, 場合, なら) is a shortage's conditional
    ending (〜が少なくなったら, 〜が減ってきたら; remark_shapes.tsv shortage): conditionals.tsv makes the sentence an
    option, but only a top-up after it hangs on what is seen; any other operation follows it as a temporal clause
    (「汁気が少なくなったら火を止める」 is heat_off, as 「煮汁が煮詰まったら火を止める」)."""
    ends = set(_shortage_ends(morphemes))
    if not ends or _judgement_end(morphemes) >= 0:
        return False
    patterns = _shapes().conditions
    for pattern in patterns:
        start = text.find(pattern)
        while start >= 0:
            if start + len(pattern) not in ends:
                return False
            start = text.find(pattern, start + 1)
    return True


def _remedies_a_shortage(morphemes: tuple[Morpheme, ...]) -> bool:
    """With no task: after a shortage's conditional (〜が減ってきたら), the predicate is a top-up written as a verbal
    noun with する (差し水をする; remark_shapes.tsv topup): the remedy, conditional."""
    ends = _shortage_ends(morphemes)
    head = _predicate_head(morphemes)
    if head is not None and head.key == "事" and morphemes.index(head) > 0 and \
            morphemes[morphemes.index(head) - 1].pos1 == "動詞":
        head = morphemes[morphemes.index(head) - 1]  # 差し水をすること: an instruction written with こと
    if head is not None and head.key == "為る":
        index = morphemes.index(head)
        if index >= 2 and morphemes[index - 1].surface == "を" and morphemes[index - 2].pos1 == "名詞":
            head = morphemes[index - 2]  # 差し水|を|する: the verbal noun is the act
    return bool(ends) and head is not None and head.start >= ends[0] and \
        bool(_spelled(morphemes, head) & _shapes().topups)


def _excess_judged(morphemes: tuple[Morpheme, ...], result: SentenceTasks) -> bool:
    """A degree judged, too much (過ぎる after a verb's or adjective's stem; remark_shapes.tsv excess) in a conditional
    form (煮詰まりすぎたら, 焼きすぎれば, 減りすぎていたら), and every task the remedy in the clause after it, or the
    verb of the state itself (煮詰まり|すぎたら): the remedy hangs on a judgement, conditional (rule 8)."""
    if not result.tasks:
        return False
    excess = _shapes().excess
    for i in range(1, len(morphemes) - 1):
        m = morphemes[i]
        if not (m.pos1 == "動詞" and m.lemma in excess and morphemes[i - 1].pos1 in ("動詞", "形容詞", "形状詞") and
                morphemes[i - 1].end == m.start):
            continue
        j = i + 1
        if j + 1 < len(morphemes) and morphemes[j].surface in ("て", "で") and morphemes[j].pos2 == "接続助詞" and \
                morphemes[j + 1].pos2 == "非自立可能":
            j += 2  # 減りすぎ|て|い|たら, すぎ|て|しまっ|たら
        if j >= len(morphemes) or not (_is_conditional_ending(morphemes[j]) or
                                       morphemes[j].surface == "なら" and morphemes[j].pos1 == "助動詞"):
            continue
        judged = morphemes[j].end
        clause_start = max((c.end for c in morphemes[:i] if c.surface in ("、", ",")), default=0)
        clause_end = _clause_end(morphemes, judged)
        return all(t.verb is not None and (judged <= t.verb.start < clause_end or
                                           clause_start <= t.verb.start < m.start) for t in result.tasks) and \
            any(t.verb.start >= judged for t in result.tasks)
    return False


def _approves_a_state(morphemes: tuple[Morpheme, ...]) -> bool:
    """The sentence ends on a word that approves a state (remark_shapes.tsv approval: OK, 大丈夫), before only the
    copula, right after a conditional form (表面にツヤがあればOKです, 粉っぽさがなくなればOK): what to look for."""
    end = _predicate_end(morphemes)
    while end > 0 and morphemes[end - 1].pos1 == "助動詞" and morphemes[end - 1].lemma in ("です", "だ"):
        end -= 1
    if end < 3 or morphemes[end - 1].surface not in _shapes().approvals:
        return False
    before = morphemes[end - 2]
    return _is_conditional_ending(before) and morphemes[end - 3].pos1 in ("動詞", "助動詞")


def _is_an_account(morphemes: tuple[Morpheme, ...], result: SentenceTasks) -> bool:
    """A topic that places the sentence in the past or in another person's kitchen (今回は, 昔は, 母は;
    remark_shapes.tsv account) before the first task's verb, and a predicate in the past tense (…加熱しました,
    …足していました): the writer's account, not an instruction (spec section 2, 今回は冷凍のものを使った)."""
    first_verb = min((t.verb.start for t in result.tasks if t.verb is not None), default=-1)
    if first_verb < 0:
        return False
    accounts = _shapes().accounts
    if not any(m.pos1 == "名詞" and m.surface in accounts and following.surface in ("は", "も") and
               following.pos1 == "助詞" and m.start < first_verb for m, following in zip(morphemes, morphemes[1:])):
        return False
    end = _predicate_end(morphemes)
    return end > 0 and morphemes[end - 1].pos1 == "助動詞" and morphemes[end - 1].lemma == "た"


def _offers_an_option_to_eat_with(text: str, morphemes: tuple[Morpheme, ...], matches: tuple[CodeMatch, ...]) -> bool:
    """An option (conditionals.tsv clause or framing: お好みで, あれば) over an operation the sentence names, and a
    predicate that invites the reader to eat (remark_shapes.tsv eating), tried or not (「お好みで卵黄をのせて、崩しながら
    食べてみてください」): the invitation is a serving suggestion, so the sentence's only action is the option, conditional
    (rule 8), not a remark because of 〜てみて; with no option (「チーズをのせて焼いてみてね」) it stays a remark."""
    head = _predicate_head(morphemes)
    if head is None or head.key not in _shapes().eating:
        return False
    option = min((text.find(p) for p in _shapes().options if p in text), default=-1)
    return option >= 0 and any(m.code.type is CodeType.V and m.first < len(morphemes) and
                               option < morphemes[m.first].start < head.start and morphemes[m.first].key != head.key
                               for m in matches)


def _is_the_writers_topic(morphemes: tuple[Morpheme, ...], i: int) -> bool:
    """Token ``i`` is the writer, or the writer's household, as the topic: a first-person pronoun before は or も
    (私は, 僕も; remark_shapes.tsv writer), or a household noun (我が家, うち; household) opening a clause before は,
    も, では (「うちでは玉ねぎを多めに入れます」; 「熱いうちは」 after a verb is a time, no household)."""
    m = morphemes[i]
    following = morphemes[i + 1:i + 3]
    if not following or following[0].pos1 != "助詞":
        return False
    topic = following[0].surface in ("は", "も") or \
        following[0].surface == "で" and len(following) > 1 and following[1].surface in ("は", "も")
    if m.pos1 == "代名詞" and m.surface in _shapes().writers:
        return following[0].surface in ("は", "も")
    opens = i == 0 or morphemes[i - 1].pos1 in _SYMBOLS
    return topic and opens and m.pos1 == "名詞" and m.surface in _shapes().households


def _supposes_the_writer(morphemes: tuple[Morpheme, ...]) -> bool:
    """A first-person pronoun (remark_shapes.tsv writer) then a conditional of the copula (hypothetical: 私なら,
    僕だったら) opens the sentence, and it ends on no request: the writer's own case, an opinion (a Q&A answer's
    「私なら、ここで少しみりんを足しますね」), not an option hanging on the food's state."""
    shapes = _shapes()
    for i, m in enumerate(morphemes[:3]):
        if m.pos1 == "代名詞" and m.surface in shapes.writers:
            following = "".join(x.surface for x in morphemes[i + 1:i + 3])
            if not any(following.startswith(p) for p in shapes.hypothetical):
                return False
            return _predicate_end(morphemes) > 0 and _ends_on_no_request(morphemes)
    return False


def _tells_of_the_writer(morphemes: tuple[Morpheme, ...], result: SentenceTasks) -> bool:
    """The first person is the topic (私は, 僕も; remark_shapes.tsv writer) before the first task's verb and the
    sentence ends on no request (〜てください, 〜てね): it tells what the writer does, not what the reader is to do."""
    first_verb = min((t.verb.start for t in result.tasks if t.verb is not None), default=-1)
    if first_verb < 0:
        return False
    if not any(m.start < first_verb and _is_the_writers_topic(morphemes, i) for i, m in enumerate(morphemes)):
        return False
    return _ends_on_no_request(morphemes)


def _ends_on_no_request(morphemes: tuple[Morpheme, ...]) -> bool:
    """The sentence's predicate asks nothing of the reader: no request ending (〜てください, 〜てね; remark_shapes.tsv
    consequence) and no imperative form."""
    end = _predicate_end(morphemes)
    ending = "".join(m.surface for m in morphemes[:end])
    return not ending.endswith(_shapes().requests) and morphemes[end - 1].conj_form[:2] != "命令"


def _only_negated_or_manner_verbs(morphemes: tuple[Morpheme, ...]) -> bool:
    """Every verb is negated (混ぜないで, 触らずに) or a manner (すくうように), at least one of them: the sentence
    says how, or what not to do, and asks for no act (「ぐるぐる混ぜないで、下からすくうように、そうそう、上手！」)."""
    verbs = [i for i, m in enumerate(morphemes) if m.pos1 == "動詞" and m.pos2 != "非自立可能"]
    if not verbs:
        return False
    for i in verbs:
        j = i + 1
        while j < len(morphemes) and morphemes[j].pos1 == "動詞" and morphemes[j].pos2 == "非自立可能":
            j += 1  # 〜させ, 〜すぎ: auxiliary verbs after the verb
        following = morphemes[j] if j < len(morphemes) else None
        if following is None or not (following.pos1 == "助動詞" and following.lemma in ("ない", "ず", "ぬ") or
                                     following.surface == "よう" and following.pos1 == "形状詞"):
            return False
    return True


def _embedded_question_end(morphemes: tuple[Morpheme, ...]) -> int:
    """The character offset after the last embedded question, a か after a verb or its auxiliary with a verb after
    it (「りんごを入れるかどうかは家庭によって分かれます」, 「大きさがどう変わったか、班で話し合おう」), or -1: what is
    asked about is not instructed."""
    found = -1
    for i in range(1, len(morphemes) - 1):
        m, before = morphemes[i], morphemes[i - 1]
        if m.surface == "か" and m.pos1 == "助詞" and before.pos1 in ("動詞", "助動詞") and \
                any(later.pos1 == "動詞" for later in morphemes[i + 1:]):
            found = m.end
    return found


def _carries_a_task(tasks, token: Morpheme) -> bool:
    """Whether ``token`` lies inside the words of a task's verb (火にかける: かける)."""
    return any(t.verb is not None and t.verb.start <= token.start < t.verb.start + len(t.verb.surface) for t in tasks)


def _offers_a_variant_to_some(text: str, morphemes: tuple[Morpheme, ...]) -> bool:
    """The sentence opens on a topic or case before a comma that names an allergy or another information word
    (remark_shapes.tsv information: 「大豆アレルギーの方は、」, 「小麦アレルギーの場合は、」, 「…のお子さんには、」) and its
    predicate is a verb (代えてください, 選んでください, 使うこともできます): a variant of the recipe for those readers, an
    action that hangs on their case (spec section 2: conditional), not an information line."""
    head, comma, _ = text.partition("、")
    if not comma or not head.rstrip().endswith("は") or not any(p in head for p in _shapes().information):
        return False
    predicate = _predicate_head(morphemes)
    return predicate is not None and predicate.pos1 == "動詞" and predicate.start > len(head)


def _is_information_line(text: str, morphemes: tuple[Morpheme, ...], result: SentenceTasks,
                         matches: tuple[CodeMatch, ...]) -> bool:
    """「使う道具：フライパン、菜箸」, 「アレルギー表示：卵、乳」: a short label and a colon, then no verb, and no task but
    the complemented add of a list of foods, the label naming no food (「たれ：しょうゆ、みりん」 may list what to add)."""
    head, colon, tail = text.strip().partition(next((c for c in text if c in _LABEL_SEPARATORS), "\0"))
    if not colon or not tail.strip() or not has_japanese(head) or len(head.strip()) > _LABEL_MAX_CHARS or \
            any(c in head for c in "、。,"):
        return False  # 「A：しょうゆ、みりん」: a group's mark over its foods, no label
    colon_at = len(text) - len(text.lstrip()) + len(head)
    before = [m for m in morphemes if m.end <= colon_at and m.pos1 not in _SYMBOLS]
    if not before or before[-1].pos1 not in ("名詞", "接尾辞"):
        return False  # 「仕上げに：ねぎ、ごま」: an adverbial phrase, no label
    if any(m.pos1 == "動詞" and m.start > colon_at for m in morphemes):
        return False
    if any(not t.complemented for t in result.tasks):
        return False
    label_food = any(m.code.type in _FOOD_TYPES and m.first < len(morphemes) and morphemes[m.first].start < colon_at
                     for m in matches)
    return not (result.tasks and label_food)


def _spelled(morphemes: tuple[Morpheme, ...], word: Morpheme) -> set[str]:
    """The ways a word may be listed: its dictionary form, its surface, and with the prefix before it (お願い)."""
    forms = {word.key, word.surface}
    index = morphemes.index(word)
    if index > 0 and morphemes[index - 1].pos1 == "接頭辞":
        forms.add(morphemes[index - 1].surface + word.surface)
    return forms


def _nominal_statement(morphemes: tuple[Morpheme, ...]) -> bool:
    """A noun predicate with no copula after a nominalised clause (…生かすのが和食の基本, 大切なのは火加減)."""
    end = _content_end(morphemes)
    if end < 3 or morphemes[end - 1].pos1 not in ("名詞", "代名詞"):
        return False
    nominalisers = _shapes().nominalisers
    return any(morphemes[i].surface + morphemes[i + 1].surface in nominalisers and morphemes[i + 1].pos1 == "助詞"
               for i in range(end - 2))


def _advises_on_an_operation(morphemes: tuple[Morpheme, ...], result: SentenceTasks) -> bool:
    """The predicate is a verb that stands for an operation already instructed (行う, やる, 作業する; remark_shapes.tsv
    proverb), and every task lies in a reason clause or in a relative clause naming the state to act in (〜した状態で,
    〜したまま; state): 「火にかけたままにすると…ので、必ず火から下ろした状態で行ってください」."""
    head = _predicate_head(morphemes)
    if head is None or not _spelled(morphemes, head) & _shapes().proverbs:
        return False
    reason_end = _last_reason_end(morphemes)
    states = _shapes().states

    def in_a_state(task) -> bool:
        k = _after_verb(morphemes, task, past_suffixes=True)  # 火から下ろし: the verb's words end at 下ろし
        return 0 <= k < len(morphemes) and morphemes[k].surface in states

    return bool(result.tasks) and all(t.verb is not None and (t.verb.start < reason_end or in_a_state(t))
                                      for t in result.tasks)


def refine_in_context(morphemes: tuple[Morpheme, ...], result: SentenceTasks, reason: Exclusion | None, note: str,
                      previous) -> tuple[Exclusion | None, str]:
    """The exclusion of a sentence settled by the sentence before it in the step (``previous``, a
    :class:`kitchen_planner.types.SentenceAnalysis` or ``None``): see the module's rules."""
    if previous is not None and reason is Exclusion.NO_COOKING and \
            not any(unicodedata.category(c)[0] in "LN" for m in morphemes for c in m.surface):
        return None, "only marks after a sentence (a stray 』 of a scanned page): no words, nothing to exclude"
    if previous is not None and reason is not Exclusion.REFERENCE and \
            (_is_label_line(previous.text) or previous.note == _UNDER_A_LABEL):
        return Exclusion.COMMENT, _UNDER_A_LABEL  # 「附記。」「…添えるがよい。」: the note the label opens (rule 8)
    if reason is not None or not result.tasks or previous is None:
        return reason, note
    if previous.excluded is None and previous.tasks and _reason_spans_any(morphemes) and \
            _repeats(result.tasks, previous.tasks):
        return Exclusion.COMMENT, "repeats the instruction before with its reason: an explanation"
    if previous.excluded is None and any(t.operation == "serve" or t.operation == "transfer" and any(
            c.type is CodeType.U and not c.inferred for c in t.codes) for t in previous.tasks) and \
            any(t.operation == "wash" for t in result.tasks) and all(t.operation in _CLEANS for t in result.tasks) and \
            not any(c.type in _FOOD_TYPES for t in result.tasks for c in t.codes) and \
            any(c.type is CodeType.E and not c.inferred for t in result.tasks for c in t.codes):  # the pan washed
        return Exclusion.COMMENT, "washes up after the dish is served (皿に盛る。フライパンは冷めてから洗う。): after the fact"
    if previous.excluded is not None and any(m.surface == "ば" and m.pos2 == "接続助詞" for m in previous.morphemes):
        text = "".join(m.surface for m in morphemes)
        opening = next((m.end for m in morphemes if m.surface in ("たら", "だら") and m.pos1 == "助動詞"), -1)
        if opening >= 0 and any(p in text for p in _shapes().more) and \
                all(t.verb is not None and t.verb.start >= opening for t in result.tasks):
            return Exclusion.CONDITIONAL, "the other outcome of the test before (〜ば…。〜たら、さらに…)"
    return reason, note


def _reason_spans_any(morphemes: tuple[Morpheme, ...]) -> bool:
    return next(iter(_reason_spans(morphemes)), None) is not None


def _repeats(tasks, previous_tasks) -> bool:
    """Every task's operation is one of ``previous_tasks``, on foods they name (no new food)."""
    operations = {t.operation for t in previous_tasks}
    foods = {c.word for t in previous_tasks for c in t.codes if c.type in _FOOD_TYPES}
    return all(t.operation in operations and all(c.word in foods for c in t.codes if c.type in _FOOD_TYPES)
               for t in tasks)


def _chooses_what_to_use(morphemes: tuple[Morpheme, ...], result: SentenceTasks) -> bool:
    """The predicate is a verb of using (remark_shapes.tsv use) and every task lies in a relative clause, its verb
    followed (after auxiliaries) by a noun or by ばかり/だけ: 「…出したばかりの冷たいものを使ってください」."""
    head = _predicate_head(morphemes)
    if head is None or not _spelled(morphemes, head) & _shapes().uses or _carries_a_task(result.tasks, head):
        return False

    def relative(task) -> bool:
        k = _after_verb(morphemes, task)
        return 0 <= k < len(morphemes) and (morphemes[k].pos1 == "名詞" or morphemes[k].pos2 == "副助詞")

    return bool(result.tasks) and all(relative(t) for t in result.tasks)


# A markdown heading line: the whole line in bold (**…**, __…__) or after one to six # and a space.
_MARKDOWN_HEADING = re.compile(r"\*\*([^*]+)\*\*|__([^_]+)__|#{1,6}[ 　]+(.+)")
_BRACKETS = (("【", "】"), ("＜", "＞"), ("<", ">"), ("［", "］"), ("[", "]"), ("《", "》"), ("〈", "〉"), ("〔", "〕"))


def _is_bare_heading(text: str) -> bool:
    """A line that is only a heading: bracketed words with Japanese in them (【仕上げ】, ＜ソースを作る＞; not a
    tips label, handled before), a markdown heading (session 13: the whole line in bold, 「**卵液を作る**」, or after
    #: 「## 生地を作る」), or a heading word of headings.tsv after a decoration mark or alone (■下準備), also with
    the mark repeated after it (session 14: ◆下ごしらえ◆, as ★ポイント★ decorates a tips label)."""
    line = text.strip().rstrip("。.！!：:")
    markdown = _MARKDOWN_HEADING.fullmatch(line)
    if markdown is not None:
        inner = next(group for group in markdown.groups() if group is not None).strip()
        return 2 <= len(inner) <= 20 and has_japanese(inner) and not inner.startswith(_shapes().bracketed_tips) and \
            inner.rstrip("：: ") not in _shapes().tips_labels
    for opening, closing in _BRACKETS:
        if line.startswith(opening) and line.endswith(closing) and line.count(closing) == 1:
            inner = line[len(opening):-len(closing)].strip()
            tips = default_phrases()["tips"].patterns()
            return 2 <= len(inner) <= 20 and has_japanese(inner) and inner not in tips and \
                not line.startswith(_shapes().bracketed_tips + _shapes().reader_labels)
    return _without_leading_marks(line).rstrip(_DECORATIONS + " 　") in _shapes().headings  # ◆下ごしらえ◆ too


def _without_leading_marks(line: str) -> str:
    """The line without the decoration marks, pictographs and spaces before its first word (■下準備, 🥣 下ごしらえ:
    an emoji, Unicode category So, decorates a heading as ■ does; session 13)."""
    k = 0
    while k < len(line) and (line[k] in _DECORATIONS + " 　\ufe0f\u200d" or unicodedata.category(line[k]) == "So"):
        k += 1
    return line[k:]


_NOTE_MARKS = "※"  # a mark that opens a note (spec 3a rule 8: advice in a ※ note); ★ and ☆ are group marks too


def opens_a_note(text: str) -> bool:
    """The text opens a note, never a step's title (spec 3a rules 8, 9): a ※ mark (「※使用する米粉は…」), or a
    bracketed label that is a tips.tsv label (「【注意】片栗粉は…」, 【ポイント】, 【メモ】).  The label opens a sentence
    judged by its content; it ends none (webstyle8, webstyle9 and webstyle10 NOTES).  A longer label (【月齢メモ】) is
    still split off, then read with the note it heads (pipeline.analyze_recipe)."""
    line = text.lstrip(" 　")
    if line.startswith(_NOTE_MARKS):
        return True
    for opening, closing in _BRACKETS:
        if line.startswith(opening) and closing in line:
            inner = line[len(opening):line.index(closing)].strip()
            return inner in _shapes().tips_labels
    return False


def _asks(morphemes: tuple[Morpheme, ...]) -> bool:
    """The sentence ends on a final particle that asks (remark_shapes.tsv question: …振るのか, …作ろうかな)."""
    end = _content_end(morphemes)
    return end > 0 and morphemes[end - 1].pos2 == "終助詞" and morphemes[end - 1].surface in _shapes().questions


def _relative_head(morphemes: tuple[Morpheme, ...], task) -> int:
    """The index of the noun a task's verb modifies (塩を振る|タイミング), or -1 when the verb ends no relative clause."""
    k = _after_verb(morphemes, task)
    if k > 0 and morphemes[k - 1].conj_form.startswith("仮定形"):
        return -1  # 漬けたら|完成: a conditional form ends a clause, not a relative one
    return k if 0 <= k < len(morphemes) and morphemes[k].pos1 == "名詞" else -1


def _after_verb(morphemes: tuple[Morpheme, ...], task, *, past_suffixes: bool = False) -> int:
    """The index of the first morpheme after a task's verb words and the auxiliaries (and, with ``past_suffixes``,
    suffixes) that follow them; ``len(morphemes)`` at the sentence's end, -1 for a task with no verb."""
    if task.verb is None:
        return -1
    verb_end = task.verb.start + len(task.verb.surface)
    k = next((i for i, m in enumerate(morphemes) if m.start >= verb_end), len(morphemes))
    while k < len(morphemes) and (morphemes[k].pos1 == "助動詞" or past_suffixes and morphemes[k].pos2 == "接尾辞"):
        k += 1
    return k


def _describes_an_act(morphemes: tuple[Morpheme, ...], result: SentenceTasks) -> bool:
    """Every task ends a relative clause, one of whose head nouns is the subject (が) of the sentence, and the
    predicate is no task: 「塩を振るタイミングが、味を左右します」 (not 切った玉ねぎは取っておく: は marks the topic of
    an instruction, rule 12)."""
    if not result.tasks:
        return False
    heads = [_relative_head(morphemes, t) for t in result.tasks]
    if any(h < 0 for h in heads):
        return False
    subject = any(h + 1 < len(morphemes) and morphemes[h + 1].surface == "が" and morphemes[h + 1].pos2 == "格助詞"
                  for h in heads)
    head = _predicate_head(morphemes)
    return subject and head is not None and not _carries_a_task(result.tasks, head)


def _eats_what_its_clauses_describe(morphemes: tuple[Morpheme, ...], result: SentenceTasks) -> bool:
    """The predicate tells the reader to eat (remark_shapes.tsv eating) and every task ends a relative clause of
    what is eaten or when: 「冷たく冷えたところをいただきましょう」 (rule 14's 冷えた is a task only before an
    instruction); 「器に盛って、熱々を食べてください」 keeps its 盛る (a て-form, no relative clause)."""
    head = _predicate_head(morphemes)
    if not result.tasks or head is None or head.key not in _shapes().eating or _carries_a_task(result.tasks, head):
        return False
    return all(_relative_head(morphemes, t) >= 0 for t in result.tasks)


def _is_potential(morphemes: tuple[Morpheme, ...], head: Morpheme) -> bool:
    """The predicate's verb is followed by a potential auxiliary (remark_shapes.tsv potential: 入れ|られ|ます) and the
    sentence makes no request (〜られるようにしてください stays an instruction)."""
    index = morphemes.index(head)
    if index + 1 >= len(morphemes):
        return False
    following = morphemes[index + 1]
    if following.pos1 != "助動詞" or following.lemma not in _shapes().potential:
        return False
    ending = "".join(m.surface for m in morphemes[index:_content_end(morphemes)])
    return not ending.endswith(_shapes().requests)


def _asks_to_act_on_an_event(morphemes: tuple[Morpheme, ...]) -> bool:
    """A conditional form after a verb (remark_shapes.tsv event: 〜たら, 〜ば, 〜場合は) and then a predicate verb that
    asks the reader to act (an imperative, or a request of remark_shapes.tsv consequence): 「皮がくっついたら、無理に
    はがさずにもう少し待て」, 「水が減ったら、差し水をしてな」; 「すっとつぶれたら煮えとるよ」 states a result."""
    head = _predicate_head(morphemes)
    if head is None or head.pos1 not in ("動詞", "名詞"):
        return False
    events = _shapes().events
    reason_end = _last_reason_end(morphemes)  # 焦がしたら苦うなるけん、気いつけてな: the 〜たら is the reason's (session 13)
    seen = any(m.surface in events and reason_end <= m.start < head.start and morphemes[i - 1].pos1 in ("動詞", "助動詞") and
               (m.pos1 == "助動詞" and m.conj_form.startswith("仮定形") or m.pos2 == "接続助詞" or m.pos1 == "名詞")
               for i, m in enumerate(morphemes) if i > 0)
    if not seen:
        return False
    index = morphemes.index(head)
    ending = "".join(m.surface for m in morphemes[index + 1:_content_end(morphemes)])
    return head.conj_form.startswith("命令形") and not ending or ending.endswith(_shapes().requests)


def _is_degree(morphemes: tuple[Morpheme, ...], index: int) -> bool:
    """A bound verb after an adjective's stem (高|すぎ: 過ぎる) tells a degree of a state, not an act of the cook."""
    return index > 0 and morphemes[index].pos2 == "非自立可能" and morphemes[index - 1].pos1 == "形容詞"


def _nominal_predicate(morphemes: tuple[Morpheme, ...], result: SentenceTasks) -> bool:
    """The sentence ends on a noun or adjectival noun with no copula, right after its subject (a が-phrase or a
    pronoun): 「…落ち着いたくらいがベスト」, 「←これ大事」, and no task but a verb fused into that noun
    (「…くらいが焼きどき」: 焼き|どき) or a complemented one; 「塩を少々」 (after を) lists what to add."""
    end = _content_end(morphemes)
    if end < 2:
        return False
    last = morphemes[end - 1]
    if last.pos1 not in ("名詞", "形状詞") or last.pos2 in ("数詞", "固有名詞"):
        return False
    before = end - 2
    fused = None
    if morphemes[before].pos1 == "動詞" and morphemes[before].conj_form.startswith("連用形") and \
            morphemes[before].end == last.start and before > 0:
        fused = morphemes[before]  # 焼き|どき: a verb's stem compounded into the predicate noun
        before -= 1
    subject = morphemes[before]
    if not (subject.surface == "が" and subject.pos2 == "格助詞" or subject.pos1 == "代名詞"):
        return False
    return all(t.complemented or fused is not None and t.verb is not None and t.verb.start == fused.start
               for t in result.tasks)


def _suggests_a_use(text: str, result: SentenceTasks) -> bool:
    """Every task acts on no food and one puts the dish into a food marked 〜にも ("also"): 「お弁当にも入れてね」,
    「うどんにものせてみて」 suggest another use of the dish, not a step; 「鍋にも油を塗る」 acts on oil."""
    if not result.tasks or any(t.complemented or any(c.type in _FOOD_TYPES and c.role is not Role.TARGET
                                                     for c in t.codes) for t in result.tasks):
        return False
    return any(c.type in _FOOD_TYPES and c.role is Role.TARGET and
               text.startswith(_shapes().also, c.start + len(c.surface)) for t in result.tasks for c in t.codes)


# --------------------------------------------------------------------------
# Session 12: permissions and substitutes, safety reminders, prohibitions, work already done, appliance control

_OPENERS = "（(「『【［["
_CLOSERS = "）)」』】］]"
_CONCESSIVE = ("けど", "けれど", "けれども", "が", "し")  # 〜でもいいけど、…: what follows is done for the alternative


def _outside_brackets(morphemes: tuple[Morpheme, ...]) -> list[bool]:
    """For each token, whether it stands outside every bracket (an aside in brackets gives nothing, rule 1)."""
    depth, outside = 0, []
    for m in morphemes:
        if m.surface in _CLOSERS:
            depth = max(0, depth - 1)
        outside.append(depth == 0 and m.surface not in _OPENERS)
        if m.surface in _OPENERS:
            depth += 1
    return outside


def _permitted_clause(morphemes: tuple[Morpheme, ...], matches: tuple[CodeMatch, ...]) -> tuple[int, bool] | None:
    """The last permission outside brackets (remark_shapes.tsv permission): 〜てもよい after a clause that names an
    operation (a V code), or a noun with でも and then よい/大丈夫/代用 (a substitute).  Returns (the character
    offset of its も, whether a concessive connective follows it: 〜でもいいけど、…), or ``None``.  A negation before
    〜ても (混ぜなくても大丈夫) permits leaving an act out, no act: ``None``."""
    shapes = _shapes()
    outside = None  # (read at the first も: most sentences have none)
    found = None
    for i in range(2, len(morphemes) - 1):
        also, joint, before = morphemes[i], morphemes[i - 1], morphemes[i - 2]
        if also.surface != "も" or also.pos1 != "助詞":
            continue
        if outside is None:
            outside = _outside_brackets(morphemes)
        if not outside[i]:
            continue
        permission = morphemes[i + 1]
        if not ({permission.surface, permission.key} & shapes.permissions):
            continue
        if joint.surface in ("て", "で") and joint.pos2 == "接続助詞":
            if before.pos1 == "助動詞" and before.lemma in ("ない", "ず", "ぬ"):
                continue  # 取らなくても大丈夫: nothing to do
            clause_start = max((m.end for m in morphemes[:i] if m.surface in ("、", ",")), default=0)
            if not any(c.code.type is CodeType.V and morphemes[c.first].start >= clause_start and c.last <= i
                       for c in matches):
                continue  # ブレンダーを使ってもOK: a tool used, no operation of section 3
            if before.key in shapes.omissions:
                continue  # 辛子は抜いても大丈夫: leaving a food out, no act (gold differs, webstyle/frozen a02 and webstyle10 d04)
        elif not (joint.surface == "で" and joint.pos2 == "格助詞" and before.pos1 == "名詞"):
            continue
        k = i + 2
        while k < len(morphemes) and (morphemes[k].pos1 in ("助動詞",) + _SYMBOLS or morphemes[k].pos2 == "終助詞" or
                                      morphemes[k].pos2 == "非自立可能" and morphemes[k].pos1 == "動詞"):
            k += 1  # です, よ, できます
        if k < len(morphemes) and morphemes[k].surface == "、" and k + 1 < len(morphemes):
            k += 1
        concessive = k < len(morphemes) and morphemes[k].surface in _CONCESSIVE and morphemes[k].pos2 == "接続助詞"
        if k < len(morphemes) and not concessive and morphemes[k].pos1 not in _SYMBOLS:
            continue  # …炒めてもよい香りが…: no predicate
        found = (also.start, concessive and joint.pos2 == "格助詞")
    return found


def _permits_an_option(text: str, morphemes: tuple[Morpheme, ...], result: SentenceTasks,
                       matches: tuple[CodeMatch, ...]) -> bool:
    """An operation or a substitute permitted (〜てもよい, 〜でもOK, 〜でも代用できます) and every task inside the permitted
    clause, or a substitute permitted and then instructions for it (「チューブでもいいけど、最後に入れてね」): the action
    is optional (spec section 2, 3a rule 8), not a remark.  A ※ note stays advice, a quotation the cook's words."""
    if text.lstrip().startswith(_NOTE_LINE_MARKS + ("「",)):
        return False
    permitted = _permitted_clause(morphemes, matches)
    if permitted is None:
        return False
    if any(p in text for p in _shapes().after_meal + _shapes().leftovers):
        return False  # 翌日は…してもいい, 残りは…にしてもいい: after the fact (rule 8), a comment
    accounts = _shapes().accounts
    if any(m.surface in accounts and following.surface in ("は", "も") and m.start < permitted[0]
           for m, following in zip(morphemes, morphemes[1:])):
        return False  # 今回は冷凍のえびを使いましたが、生のえびでも大丈夫です: the writer's account (spec section 2)
    also, for_the_substitute = permitted
    return for_the_substitute or all(t.verb is None or t.verb.start < also for t in result.tasks)


def _reminds_of_safety(morphemes: tuple[Morpheme, ...]) -> bool:
    """A word of a safety reminder or of an adult's help (remark_shapes.tsv safety: 大人, 約束, 火傷), by its surface or
    dictionary form, so that おとな and やくそく are read as 大人 and 約束."""
    safety = _shapes().safety
    return any({m.surface, m.key} & safety for m in morphemes)


def _forbids(morphemes: tuple[Morpheme, ...], result: SentenceTasks) -> bool:
    """The predicate is a noun that forbids the act named before it (remark_shapes.tsv prohibition: 焦がすは禁物なり,
    強火で炒めるのは厳禁です), or a verb's 〜ては and then a word that forbids it (混ぜてはいけません, 開けてはダメ,
    触ってはならない) after which no task comes; 〜なくてはならない (a negation before て) is an obligation, no
    prohibition."""
    prohibitions = _shapes().prohibitions
    end = _predicate_end(morphemes)
    while end > 0 and morphemes[end - 1].pos1 == "助動詞":
        end -= 1  # です, なり
    if end > 1 and morphemes[end - 1].key in prohibitions:
        # 混ぜないとダメ, 入れなければダメ: after a negation and its connective, an obligation (session 13)
        joint = morphemes[end - 2]
        return not (joint.pos2 == "接続助詞" or joint.pos1 == "助動詞" and joint.lemma == "た") or \
            _forbids_after_a_condition(morphemes, result)
    for i in range(1, len(morphemes) - 2):
        joint, topic, word = morphemes[i], morphemes[i + 1], morphemes[i + 2]
        if joint.surface in ("て", "で") and joint.pos2 == "接続助詞" and topic.surface == "は" and \
                topic.pos1 == "助詞" and word.surface in prohibitions and \
                not (morphemes[i - 1].pos1 == "助動詞" and morphemes[i - 1].lemma in ("ない", "ず", "ぬ")):
            return all(t.verb is None or t.verb.start < joint.start for t in result.tasks)
    return False


def _tells_what_is_done(morphemes: tuple[Morpheme, ...], result: SentenceTasks) -> bool:
    """Every task's verb carries a suffix that says it is already done (remark_shapes.tsv done: カット済みです,
    下茹で済みの大根): information about the food, no instruction."""
    done = _shapes().done
    if not result.tasks:
        return False
    for task in result.tasks:
        k = _after_verb(morphemes, task)
        if not (0 <= k < len(morphemes) and {morphemes[k].key, morphemes[k].surface} & done):
            return False
    return True


def _clause_predicates(morphemes: tuple[Morpheme, ...]) -> Iterator[Morpheme]:
    """The last verb of each clause (a verb before a comma, 〜て, an auxiliary or the sentence's end; for a verbal
    noun with する, the noun), in order, found as they are asked for: まぜ技ユニットを本体に取り付け、内鍋をセットする
    gives 取り付け and セット, not the まぜ fused into the noun まぜ技."""
    for i, m in enumerate(morphemes):
        if m.pos1 != "動詞":
            continue
        following = morphemes[i + 1] if i + 1 < len(morphemes) else None
        if following is not None and not (following.pos1 in ("助動詞",) + _SYMBOLS or following.pos2 == "接続助詞"):
            continue
        bound = m.pos2 == "非自立可能" and i > 0 and morphemes[i - 1].surface in ("て", "で") and \
            morphemes[i - 1].pos2 == "接続助詞"
        if m.key == "為る" and i > 0 and morphemes[i - 1].pos1 == "名詞":
            yield morphemes[i - 1]  # セットする: the verbal noun
        elif not bound:
            yield m  # ふたをして, 「密封」にし: する itself, no appliance verb; 〜ておく, 〜てください: bound


def _works_an_appliance(morphemes: tuple[Morpheme, ...]) -> bool:
    """Every clause ends on a verb that works an appliance (remark_shapes.tsv appliance: 取り付ける, セットする, 押す,
    選ぶ, 設定する) or acts on a control of it (appliance_control: スイッチを入れる, 電源を切る): a person's act on the
    appliance, no cooking motion of spec section 3."""
    appliance, controls = _shapes().appliance, _shapes().controls
    predicates = 0
    for predicate in _clause_predicates(morphemes):  # (the first clause that works no appliance ends the search)
        predicates += 1
        if predicate.key in appliance or predicate.surface in appliance:
            continue
        index = morphemes.index(predicate)
        start = max((i + 1 for i in range(index) if morphemes[i].surface in ("、", ",") or
                     morphemes[i].surface in ("て", "で") and morphemes[i].pos2 == "接続助詞"), default=0)
        objects = [morphemes[i - 1] for i in range(start + 1, index)
                   if morphemes[i].surface == "を" and morphemes[i].pos2 == "格助詞"]
        if not any(o.key in controls or o.surface in controls for o in objects):
            return False  # スイッチを入れる, スタートボタンを押す: a control acted on
    return predicates > 0


def _sets_an_appliance(morphemes: tuple[Morpheme, ...]) -> bool:
    """With no task: every clause works an appliance (:func:`_works_an_appliance`), the last one has a を-object and
    no negation (「タイマーを15分にセットしました」, a device's report, 「予約キーで時刻を設定する」): an act on the
    appliance, no-cooking, not the writer's account; 「強く押さないで」 forbids, it works nothing (session 14)."""
    if not _works_an_appliance(morphemes):
        return False
    head = _predicate_head(morphemes)
    if head is None:
        return False
    index = morphemes.index(head)
    clause_start = max((i + 1 for i in range(index) if morphemes[i].surface in ("、", ",")), default=0)
    after = morphemes[index + 1:_predicate_end(morphemes)]
    return any(m.surface == "を" and m.pos2 == "格助詞" for m in morphemes[clause_start:index]) and \
        not any(m.pos1 == "助動詞" and m.lemma in _NEGATIONS for m in after)


def _states_to_the_reader(morphemes: tuple[Morpheme, ...]) -> bool:
    """The predicate is a verb in its plain form and then the final particle よ (remark_shapes.tsv final): 「遠足にも
    持っていけるよ」, 「ふっくらふくらむよ」 tell the reader what can be done or what happens, no instruction (a request
    ends on 〜て, 〜てね, an imperative or 〜よう)."""
    end = _content_end(morphemes)
    while end > 0 and morphemes[end - 1].surface in ("ね", "な") and morphemes[end - 1].pos2 == "終助詞":
        end -= 1  # 〜よね
    if end < 2 or morphemes[end - 1].surface != "よ" or morphemes[end - 1].pos2 != "終助詞":
        return False
    verb = morphemes[end - 2]
    return verb.pos1 == "動詞" and verb.conj_form.startswith("終止形")


_UNDER_A_LABEL = "a note under a label line of its own (附記。, メモ), advice"


def _is_label_line(text: str) -> bool:
    """A sentence that is only a tips or note label (tips.tsv: 附記。, メモ：, 【ポイント】), decoration marks and closing
    marks aside: what follows it in the step is the note."""
    line = text.strip().strip(_DECORATIONS + _OPENING_BRACKETS + _CLOSING_BRACKETS + "【。．.！!：: 　")
    return bool(line) and line in _shapes().tips_labels


# --------------------------------------------------------------------------
# Session 13: the final predicate by kind (vocab/phrases/exclusion_predicates.tsv): a statement by a copula or a verb
# of state, a result after 〜たら, an act forbidden after 〜たら/〜ては/〜と, an operation named as the topic


@dataclass(frozen=True)
class _PredicateKinds:
    copula: frozenset[str]
    stative: frozenset[str]
    result: frozenset[str]
    forbidding: tuple[str, ...]  # longest first
    progressive: frozenset[str]  # いる, おり, まいり after 〜て: a state or a practice going on
    persons: frozenset[str]  # 大人, 子ども: a subject the sentence may instruct
    work: frozenset[str]  # 作業: the work at hand
    saying: frozenset[str]  # 言う, 申す, 呼ぶ after a quotative と
    degree: frozenset[str]  # くらい, 程度 before が: a state told as a degree (…浮いてくるくらいが目安です)


@functools.lru_cache(maxsize=1)
def _predicate_kinds() -> _PredicateKinds:
    table = default_phrases()["exclusion_predicates"]
    return _PredicateKinds(copula=frozenset(table.patterns("copula")), stative=frozenset(table.patterns("stative")),
                           result=frozenset(table.patterns("result")), forbidding=table.patterns("forbidding"),
                           progressive=frozenset(table.patterns("progressive")),
                           persons=frozenset(table.patterns("person")), work=frozenset(table.patterns("work")),
                           saying=frozenset(table.patterns("saying")), degree=frozenset(table.patterns("degree")))


_NEGATIONS = ("ない", "ず", "ぬ")
_SUFFICIENT = ("良い", "善い")  # 〜たらいい, 〜たらええ: 'just do it', an instruction (comments.tsv sufficient)  # 混ぜないとダメ, 入れなかったら: a negation before the connective, an obligation


def _copula_start(morphemes: tuple[Morpheme, ...]) -> int:
    """The token index of the copula that ends the sentence after a noun, adjectival noun or pronoun (…お手伝いです,
    …修行でございます, …時間でもあります, …宝物だよ; exclusion_predicates.tsv copula), or -1."""
    copula = _predicate_kinds().copula
    end = _predicate_end(morphemes)
    k = end
    while k > 0 and morphemes[k - 1].pos1 == "助動詞" and morphemes[k - 1].lemma in ("ます", "です", "だ"):
        k -= 1  # です, だ, ます after ござい/あり
    if k < end and k > 0 and morphemes[k].lemma in copula and morphemes[k].surface != "で" and \
            morphemes[k - 1].pos1 in ("名詞", "形状詞", "代名詞"):
        return k  # …お手伝いです, …宝物だ
    if k > 1 and morphemes[k - 1].pos1 == "動詞" and morphemes[k - 1].surface in copula:
        joint = k - 2  # ござい|ます, あり|ます, ある: the verb after the copula's で (and も)
        if morphemes[joint].surface == "も" and morphemes[joint].pos1 == "助詞":
            joint -= 1
        if joint > 0 and morphemes[joint].surface == "で" and morphemes[joint - 1].pos1 in ("名詞", "形状詞", "代名詞"):
            return joint
    if end > 1 and morphemes[end - 1].surface in copula and morphemes[end - 1].pos1 == "助動詞" and \
            morphemes[end - 1].lemma == "なり" and morphemes[end - 2].pos1 in ("名詞", "形状詞"):
        return end - 1  # …楽しみなり
    return -1


def _states_by_its_predicate(morphemes: tuple[Morpheme, ...]) -> bool:
    """With no operation: the predicate is a copula after a noun (「…何よりの修行でございます」) or a verb of state
    (「…雨の音にも似ております」, 「…根気が要ります」; exclusion_predicates.tsv copula and stative): the sentence states,
    a comment, not an act the robot cannot do (no-cooking is for an instruction: 「心を込めて祈る」)."""
    if _copula_start(morphemes) >= 0:
        return True
    head = _predicate_head(morphemes)
    if head is None or head.pos1 != "動詞" or head.key not in _predicate_kinds().stative:
        return False
    after = morphemes[morphemes.index(head) + 1:_predicate_end(morphemes)]
    return not any(m.pos1 == "助動詞" and m.lemma in _NEGATIONS + ("た",) for m in after)  # 似ていない, 違った: left


def _conditional_connective(morphemes: tuple[Morpheme, ...], i: int) -> int:
    """The token count of the connective at ``i`` right after a verb or its auxiliary that opens a clause of
    consequence: 〜たら (the auxiliary た in its conditional form), 〜ては/〜では, 〜ちゃ/〜じゃ, 〜と; 0 if none, or if a
    negation comes before it (混ぜないとダメ: an obligation)."""
    if i == 0 or morphemes[i - 1].pos1 not in ("動詞", "助動詞"):
        return 0
    before, m = morphemes[i - 1], morphemes[i]
    if before.pos1 == "助動詞" and before.lemma in _NEGATIONS:
        return 0
    if m.pos1 == "助動詞" and m.lemma == "た" and m.conj_form.startswith("仮定形"):
        return 1
    if m.pos2 == "接続助詞" and m.surface in ("て", "で") and i + 1 < len(morphemes) and \
            morphemes[i + 1].surface == "は" and morphemes[i + 1].pos1 == "助詞":
        return 2
    if m.surface in ("ちゃ", "じゃ") and m.pos1 == "助詞":
        return 1
    if m.surface == "と" and m.pos2 == "接続助詞" and before.surface not in ("て", "で", "た", "だ"):
        return 1
    return 0


def _forbids_after_a_condition(morphemes: tuple[Morpheme, ...], result: SentenceTasks) -> bool:
    """A verb's 〜たら, 〜ては, 〜ちゃ or 〜と, then only a word that forbids it and particles, auxiliaries or marks
    (「混ぜすぎたらあかんで！」, 「捨てたらいかんよ」, 「開けちゃダメ」; exclusion_predicates.tsv forbidding), and every task
    before it: a warning, the act is not to be done (a comment, as 〜てはいけない in :func:`_forbids`)."""
    forbidding = _predicate_kinds().forbidding
    end = _content_end(morphemes)
    for i in range(1, end):
        width = _conditional_connective(morphemes, i)
        if not width:
            continue
        tail, k = "", i + width
        while k < end and len(tail) < max(map(len, forbidding), default=0):
            tail += morphemes[k].surface
            k += 1
            if tail in forbidding:
                break
        if tail in forbidding and all(m.pos1 in ("助詞", "助動詞") + _SYMBOLS for m in morphemes[k:end]):
            return all(t.verb is None or t.verb.start < morphemes[i].start for t in result.tasks)
    return False


def _tells_a_result(morphemes: tuple[Morpheme, ...], result: SentenceTasks) -> bool:
    """Every task before a verb's 〜たら, then a predicate of a result (「これ入れたら、ふわっふわになんねん」, 「…休ませと
    いたら、よりトロっとなるで」: なる, exclusion_predicates.tsv result) with no を-object and no request after it: the
    sentence tells what comes of the act, a comment; a temporal clause before an instruction (「煮立ったら弱火にする」,
    its predicate an operation) is kept."""
    if not result.tasks:
        return False
    end = _content_end(morphemes)
    opening = max((i for i in range(1, end) if morphemes[i].pos1 == "助動詞" and
                   _conditional_connective(morphemes, i) == 1), default=-1)  # the last 〜たら
    if opening < 0 or any(t.verb is None or t.verb.start >= morphemes[opening].start for t in result.tasks):
        return False
    after = morphemes[opening + 1:end]
    if any(m.surface == "を" and m.pos2 == "格助詞" for m in after) or \
            "".join(m.surface for m in after).endswith(_shapes().requests):
        return False
    results = _predicate_kinds().result
    k = len(after)
    while k > 0 and after[k - 1].surface not in results and (
            after[k - 1].pos1 in ("助詞", "助動詞", "感動詞") + _SYMBOLS or
            after[k - 1].pos2 == "非自立可能" and k > 1 and after[k - 2].surface in ("て", "で")):
        k -= 1  # なっ|て|しまう|よ; Kansai なっ|て|ま|う|で (UniDic reads まう as fillers); なん|ねん; しっとり|なる (なり)
    last = after[k - 1] if k > 0 else None
    if last is not None and last.pos1 == "形容詞" and last.key not in _SUFFICIENT:
        return True  # きれいに焼けたら、めっちゃ嬉しいで: an evaluation of what comes; 混ぜたらええねん instructs
    return last is not None and last.surface in results and \
        (last.pos1 in ("動詞", "助動詞") or k > 1 and after[k - 2].surface in ("に", "と")) and \
        not _carries_a_task(result.tasks, last)


def _evaluates_an_operation_named(morphemes: tuple[Morpheme, ...], result: SentenceTasks) -> bool:
    """Every task's operation is named only by a verbal noun that is a topic or subject (は, が right after it),
    and the sentence ends on a copula (「栗の皮むきは根気の要る仕事ですが、…良い時間でもあります」): the operation is
    talked about, not instructed, a comment."""
    if not result.tasks or _copula_start(morphemes) < 0:
        return False
    for task in result.tasks:
        if task.verb is None:
            return False
        end = task.verb.start + len(task.verb.surface)
        covered = [i for i, m in enumerate(morphemes) if m.end > task.verb.start and m.start < end]
        after = covered[-1] + 1 if covered else len(morphemes)
        if not covered or morphemes[covered[0]].pos1 != "名詞" or \
                any(morphemes[i].pos1 not in ("名詞", "接尾辞") for i in covered) or after >= len(morphemes) or \
                morphemes[after].surface not in ("は", "が") or morphemes[after].pos1 != "助詞":
            return False  # 皮むき|は, みじん|切り|は: the verbal noun, whole, then the topic
    return True


def _invites_to_eat_with(morphemes: tuple[Morpheme, ...], result: SentenceTasks) -> bool:
    """The sentence ends on a word that invites the reader to take it (remark_shapes.tsv serving: どうぞ) and every
    task's verb ends a relative clause (「キンキンに冷えたビールと一緒にどうぞ」, 「焼いたパンと一緒にどうぞ」): a serving
    suggestion, a comment; a task in a clause of its own (「器に盛って、熱いうちにどうぞ」) is an instruction, kept."""
    end = _predicate_end(morphemes)
    if not result.tasks or end == 0 or morphemes[end - 1].surface not in _shapes().serving:
        return False
    return all(_relative_head(morphemes, task) >= 0 for task in result.tasks)


def _evaluates_an_alternative(morphemes: tuple[Morpheme, ...]) -> bool:
    """The predicate is an evaluation (evaluations.tsv: 美味しい, 楽しい, おすすめ) right after a verb's 〜ても, then
    only auxiliaries, final particles and marks: 「お好みの野菜でアレンジしても楽しいですよ」 remarks on an alternative
    (the spec's 〜かけても美味しい), whatever option it names."""
    evaluations = default_phrases()["evaluations"].patterns()
    end = _content_end(morphemes)
    for i in range(1, end - 2):
        joint, also, word = morphemes[i], morphemes[i + 1], morphemes[i + 2]
        if joint.surface in ("て", "で") and joint.pos2 == "接続助詞" and also.surface == "も" and \
                morphemes[i - 1].pos1 in ("動詞", "助動詞") and word.surface.startswith(evaluations) and \
                all(m.pos1 in ("助動詞", "助詞") + _SYMBOLS for m in morphemes[i + 3:end]):
            return True
    return False


def _tells_a_practice(morphemes: tuple[Morpheme, ...]) -> bool:
    """The predicate's verb is followed by 〜て and a bound verb of a state or a practice going on (exclusion_predicates
    .tsv progressive: 〜ている, 〜ております, 〜てまいります), then only auxiliaries that are not a request, and final
    particles: 「精進料理では、…旨みを引き出してまいります」 tells, it does not instruct (〜ておく, 〜てください do)."""
    end = _predicate_end(morphemes)
    k = end
    while k > 0 and morphemes[k - 1].pos1 == "助動詞" and morphemes[k - 1].lemma in ("ます", "です", "だ"):
        k -= 1
    return k >= 3 and morphemes[k - 1].pos1 == "動詞" and morphemes[k - 1].pos2 == "非自立可能" and \
        morphemes[k - 1].surface in _predicate_kinds().progressive and morphemes[k - 2].surface in ("て", "で") and \
        morphemes[k - 2].pos2 == "接続助詞" and morphemes[k - 3].pos1 in ("動詞", "助動詞")


def _tells_what_a_subject_does(morphemes: tuple[Morpheme, ...]) -> bool:
    """The final clause (after the last comma) has its own subject marked が that is no person (exclusion_predicates
    .tsv person: 大人, 子ども), a を-object after it, and ends on a verb in a plain or polite statement (no 〜て, no
    request, no volitional or imperative form): 「このひと手間が味を左右いたします」 tells what that subject does to
    something, not what the cook is to do (as :func:`_describes_a_subject`, which takes no を-object)."""
    end = _predicate_end(morphemes)
    start = max((i + 1 for i in range(end) if morphemes[i].surface in ("、", ",")), default=0)
    clause = morphemes[start:end]
    subject = next((i for i, m in enumerate(clause) if m.surface == "が" and m.pos2 == "格助詞"), -1)
    if subject < 1 or clause[subject - 1].key in _predicate_kinds().persons or \
            clause[subject - 1].surface in _predicate_kinds().persons:
        return False
    if not any(m.surface == "を" and m.pos2 == "格助詞" for m in clause[subject + 1:]):
        return False
    if any(m.pos1 == "助動詞" and m.conj_form.startswith("仮定形") or m.pos2 == "接続助詞" for m in clause[subject + 1:]):
        return False  # 火が通ったら塩を…: the が is a subordinate clause's
    last = clause[-1] if clause else None
    return last is not None and (last.pos1 == "助動詞" and last.lemma in ("ます", "た") or
                                 last.pos1 == "動詞" and last.conj_form.startswith("終止形")) and \
        not "".join(m.surface for m in clause).endswith(_shapes().requests)


def _advises_on_the_work(morphemes: tuple[Morpheme, ...]) -> bool:
    """The predicate is the work at hand (exclusion_predicates.tsv work: 作業する, 作業を進める): with no operation,
    「手に水をつけながら作業すること」 advises on how to work, not an act of no cooking."""
    work = _predicate_kinds().work
    head = _predicate_head(morphemes)
    if head is None:
        return False
    index = morphemes.index(head)
    if head.surface == "こと" and index > 0 and morphemes[index - 1].pos1 == "動詞":
        index -= 1  # 作業を進めること: a handout's instruction, its verb before こと
        head = morphemes[index]
        if head.key == "為る" and index > 0:
            index -= 1  # 作業すること
            head = morphemes[index]
    if head.key in work or head.surface in work:
        return True
    return index >= 2 and morphemes[index - 1].surface == "を" and morphemes[index - 2].surface in work


def _names_or_reports(morphemes: tuple[Morpheme, ...]) -> bool:
    """The predicate is a verb of saying or naming right after a quotative と (exclusion_predicates.tsv saying:
    「これを「胡麻の香りを立てる」と申します」, 「この切り方を桂むきと言います」): with no operation, a name or a report."""
    head = _predicate_head(morphemes)
    if head is None or head.pos1 != "動詞" or head.key not in _predicate_kinds().saying:
        return False
    index = morphemes.index(head)
    return index > 0 and morphemes[index - 1].surface == "と" and morphemes[index - 1].pos2 == "格助詞"


def _asks_to_say(morphemes: tuple[Morpheme, ...]) -> bool:
    """A verb of saying after a quotative と (exclusion_predicates.tsv saying) in a request or imperative
    (「次のステップに進むには「次」と言ってください」): the reader is asked to act, an act that is no cooking (spec section
    2's 念じる), not a name or a report (「これを「茶巾」と申します」, a comment)."""
    return _names_or_reports(morphemes) and not _ends_on_no_request(morphemes)


def _invites_to_act(morphemes: tuple[Morpheme, ...], result: SentenceTasks) -> bool:
    """The sentence ends on か right after a volitional form (焼こうか, 混ぜましょうか) or the Kansai contraction of one,
    a verb's 未然形 (混ぜよか, 焼いてこか), and its predicate carries a task: an invitation to do it, an instruction, not
    a question to the reader (作ってみませんか, 作ろうかな stay questions)."""
    end = _content_end(morphemes)
    if end < 2 or morphemes[end - 1].surface != "か" or not result.tasks:
        return False
    before = morphemes[end - 2]
    volitional = before.conj_form.startswith(("意志推量形", "命令形")) or \
        before.pos1 == "動詞" and before.conj_form.startswith("未然形")  # 混ぜよか (UniDic: 命令形), 焼いてこか
    head = _predicate_head(morphemes)
    return volitional and head is not None and (_carries_a_task(result.tasks, head) or any(
        t.verb is not None and t.verb.start < before.start for t in result.tasks) and before.pos2 == "非自立可能")


def _conditional_only_by_a_connective(morphemes: tuple[Morpheme, ...]) -> bool:
    """The sentence opens on a pronoun and the copula's なら before a comma (それなら, Kansai ほんなら, そんなら: 'well
    then', a connective to the sentence before) and no condition marker (conditionals.tsv, condition_words.tsv) comes
    after it: the なら conditions nothing."""
    start = next((i for i, m in enumerate(morphemes) if m.pos1 not in _SYMBOLS), len(morphemes))
    if start + 2 >= len(morphemes) or morphemes[start].pos1 != "代名詞" or morphemes[start + 1].surface != "なら" or \
            morphemes[start + 2].surface not in ("、", ","):
        return False
    rest = "".join(m.surface for m in morphemes[start + 3:])
    return not any(marker in rest for marker in _shapes().conditions)


# The shapes of a sentence with no operation that states rather than instructs (a comment, not no-cooking), tried in
# this order by :func:`refine_exclusion`, each with the note it leaves.
_NO_ACTION_STATEMENTS = (
    (_is_statement, "a statement to the reader, no action"),
    (_states_by_its_predicate, "a statement: a copula or a verb of state ends it, no action"),
    (_tells_a_practice, "a state or a practice going on (〜ております, 〜てまいります), no action"),
    (_tells_what_a_subject_does, "tells what its subject does (このひと手間が味を左右します), no action"),
    (_advises_on_the_work, "advice on how to work (〜しながら作業すること), no cooking operation"),
    (_names_or_reports, "names or reports what is said (〜と申します, 〜と呼びます), no action"),
    (_describes_a_subject, "describes what happens to a subject (〜が…), no action"),
    (_ends_in_the_past, "an account in the past tense (〜た), no action"),
)
