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
- tasting on its own (「ここで味見を。」) is ``no-cooking`` (rule 8), not a remark.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

from kitchen_planner.analysis.phrases import default_phrases
from kitchen_planner.analysis.sequencing import ExclusionDecision, SentenceTasks
from kitchen_planner.analysis.textnorm import has_japanese
from kitchen_planner.types import CodeType, Exclusion, Morpheme

_SYMBOLS = ("補助記号", "記号", "空白")
# The parts of speech a statement's predicate has before its final particle or copula (noun, adjective,
# adverb, a nominalised clause 〜ん/〜の, or a fragment ending on a particle 〜までね); a verb, an auxiliary such as
# ない/た/ます or the request form 〜て makes it an instruction or an account instead.
_STATEMENT_POS = ("名詞", "代名詞", "形状詞", "形容詞", "副詞", "接尾辞", "連体詞")
_NOT_STATEMENT_PARTICLES = ("接続助詞", "終助詞")
_CLOSING_BRACKETS = "】]］>＞》〉"
_FOOD_TYPES = (CodeType.A, CodeType.F)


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


@functools.lru_cache(maxsize=1)
def _shapes() -> _Shapes:
    table = default_phrases()["remark_shapes"]
    return _Shapes(finals=frozenset(table.patterns("final")), reasons=table.patterns("reason"),
                   advice=frozenset(table.patterns("advice")), tasting=table.patterns("tasting"),
                   warnings=table.patterns("warning"), concessions=table.patterns("concession"),
                   cleanup=table.patterns("cleanup"), reader_labels=table.patterns("reader"),
                   bracketed_tips=tuple(p for p in default_phrases()["tips"].patterns() if p[-1:] in _CLOSING_BRACKETS))


def refine_exclusion(text: str, morphemes: tuple[Morpheme, ...], result: SentenceTasks,
                     decision: ExclusionDecision) -> ExclusionDecision:
    """The exclusion of one sentence, its reason settled by the sentence's shape (see the module's rules)."""
    reason = decision.reason
    if reason is not Exclusion.COMMENT and text.lstrip().startswith(_shapes().bracketed_tips):
        return ExclusionDecision(Exclusion.COMMENT, "a tips line under a bracketed label (【ポイント】)")
    if reason is not Exclusion.COMMENT and text.lstrip().startswith(_shapes().reader_labels):
        return ExclusionDecision(Exclusion.COMMENT, "a reader's comment or its reply (コメント：…)")
    if reason is None:
        if not result.tasks:
            return decision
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
        return decision
    if result.tasks:
        return decision
    shapes = _shapes()
    if reason is Exclusion.CONDITIONAL and _framed_by_an_act(morphemes):
        return ExclusionDecision(Exclusion.COMMENT, "advice on doing an act (〜するときは), no option judged")
    if (reason is Exclusion.NO_COOKING or reason is Exclusion.COMMENT and not result.commentary) and \
            any(word in text for word in shapes.tasting):  # 〜味をみながら加減するとよいでしょう stays a remark
        return ExclusionDecision(Exclusion.NO_COOKING, "tasting on its own (spec 3a rule 8)")
    if reason is Exclusion.NO_COOKING and has_japanese(text):
        if _last_reason_end(morphemes) >= 0:
            return ExclusionDecision(Exclusion.COMMENT, "gives a reason, no cooking operation")
        if _is_statement(morphemes):
            return ExclusionDecision(Exclusion.COMMENT, "a statement to the reader, no action")
        if _describes_a_subject(morphemes):
            return ExclusionDecision(Exclusion.COMMENT, "describes what happens to a subject (〜が…), no action")
        if _ends_in_the_past(morphemes):
            return ExclusionDecision(Exclusion.COMMENT, "an account in the past tense (〜た), no action")
        if any(word in text for word in shapes.warnings):
            return ExclusionDecision(Exclusion.COMMENT, "a warning (〜ないように), no cooking operation")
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
    instruction to the cook (濃さを確かめます) nor a check (指で押して、火が通っとるよ)."""
    end = _content_end(morphemes)
    if end == 0 or morphemes[end - 1].pos1 not in ("動詞", "助動詞", "助詞"):
        return False
    start = max((i + 1 for i in range(end) if morphemes[i].surface in ("、", ",")), default=0)
    clause = morphemes[start:end]
    if any(m.pos1 in ("名詞", "代名詞") for m in clause[-1:]):
        return False
    particles = [m.surface for m in clause if m.pos1 == "助詞" and m.pos2 == "格助詞"]
    acted = any(morphemes[i].pos1 == "動詞" and morphemes[i + 1].surface in ("て", "で") and
                morphemes[i + 1].pos2 == "接続助詞" for i in range(start - 1))  # 指で押して、…通っとるよ: a check
    return "が" in particles and "を" not in particles and not acted


def _reason_spans(morphemes: tuple[Morpheme, ...]):
    """(first token, end token) of each reason connective (ので, から, けん)."""
    return _spans(morphemes, _shapes().reasons)


def _spans(morphemes: tuple[Morpheme, ...], patterns: tuple[str, ...]):
    """(first token, end token) of each run of whole particle or auxiliary tokens spelling one of ``patterns``
    (longest first), none of them a case particle (炒めてから: から is 'after', no reason)."""
    for i, first in enumerate(morphemes):
        if first.pos1 not in ("助詞", "助動詞"):
            continue
        for pattern in patterns:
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
