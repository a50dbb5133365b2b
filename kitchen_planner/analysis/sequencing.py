"""Codes per sentence -> tasks: the paper's sorting rules, complements (V') and exclusions.

A sentence's items are read in text order.  Each operation verb closes a
clause and becomes a task with the codes of its clause (spec section 3a,
rules 2 to 5); a verb that is not an operation, or a state clause
(色が変わったら), closes a clause whose foods are dropped and whose
cookware, tools, heat and numbers move on to the next task (rule 5).  A
relative clause (切った玉ねぎ) takes its own codes and its head noun, which
also stays for the main clause.  The paper's sorting rules then order each
sentence into its flat form: E and U codes, C codes, then each V with the
A, F, S and T codes that it depends on; rule 1 drops an adverb S written
before an A or F that no table lists (an S-table adverb is S wherever it stands, spec 3a rule 7).  A sentence with codes but no operation gets the
complement V' the vocabulary names for its code types (「◎の調味料を。」 -> add).

The phrases these rules look for (clause endings, conditional markers, comment endings, what drain
removes, ...) are the reviewed tables of vocab/phrases (see :mod:`kitchen_planner.analysis.phrases`),
read once into :class:`_Rules`.  Sequencing one sentence is a loop over its items with a
:class:`_ClauseState` and one handler per item kind or situation.
"""

from __future__ import annotations

import dataclasses
import functools
import re
from dataclasses import dataclass, field

from kitchen_planner.types import Item, ItemKind, SentenceCodes, Code, CodeType, Exclusion, Role, Task, VocabEntry
from kitchen_planner.analysis.fastvalues import builder
from kitchen_planner.analysis.phrases import CLOSING_MARKS, TABLE_MEANINGS, PhraseTable, default_phrases
from kitchen_planner.analysis.vocabulary import Vocabulary
from kitchen_planner.analysis.morphology import kana_spelling
from kitchen_planner.analysis.textnorm import katakana_to_hiragana

FOOD = (CodeType.A, CodeType.F)
_CARRIED = (CodeType.E, CodeType.U, CodeType.T, CodeType.C)
_ADVERB_KINDS = ("manner", "degree")
_SHEET_COVERING_OPERATIONS = ("cover", "wrap", "shape")  # spec section 1: a sheet that covers or wraps is U (so is
# a sheet a food is shaped in: ラップで丸める wraps it)
# Operations that remove something (rule 6) whose idioms pair up in a て-chain for one act (rule 2a):
# ザルにあげて水気を切る, 押さえて水気を拭き取る, アクをすくって取り除く.  Not trim: ヘタを取り、種を除く is two.
_ONE_ACT_IN_A_CHAIN = ("drain", "wipe", "skim")


#: Kinds of things one of which a sentence may offer instead of another: cookware and tools (肉たたきかめん棒,
#: ざるかキッチンペーパー), foods and seasonings (塩か醤油, 牛乳か水).
_ALTERNATIVE_KINDS = (frozenset({CodeType.E, CodeType.U, CodeType.T}), frozenset({CodeType.A, CodeType.F}))


@dataclass(frozen=True)
class _Rules:
    """The phrase tables sequencing and exclusion read (vocab/phrases), turned into matchers once."""

    removed_by: dict[str, frozenset[str]]  # operation -> what it removes (rule 6)
    time_nouns: frozenset[str]
    kept_nouns: frozenset[str]  # ラップをしたまま, 火から下ろした状態で: a state kept, no act
    reason_particles: frozenset[str]  # 分離するから, 固くなるので: a consequence given as a reason
    purpose_nouns: frozenset[str]
    comment_words: frozenset[str]
    modifier_prefixes: tuple[str, ...]
    nominal_endings: frozenset[str]  # 焼くのが(コツ): a nominalised clause that a remark is about
    proportion_words: frozenset[str]  # 刻むほど(香りが移る): the more one does it, the more ...
    degree_words: frozenset[str]  # かぶるくらいの(水): a verb that measures the noun after it
    auxiliary_verbs: frozenset[str]
    evaluations: tuple[str, ...]
    conditionals: PhraseTable
    conditional_starts: frozenset[str]  # their first characters (PhraseTable.may_start, asked for every item)
    comment_endings: re.Pattern
    comment_anywhere: re.Pattern
    decisive_comment: re.Pattern
    sufficient: re.Pattern  # 〜ばOK, 〜ればよい: the clause before the ending is the instruction
    break_marks: frozenset[str]  # ☆, ♪: casual marks that end a clause before a remark
    not_procedure_start: re.Pattern
    not_procedure_end: re.Pattern
    make_dish: re.Pattern
    reference: re.Pattern
    intransitive: dict[str, str]  # UniDic key -> operation (rule 14)
    word_durations: frozenset[str]
    word_counts: frozenset[str]  # 数回: a count without a number (an S code, no adverb)
    duration_tails: tuple[str, ...]  # 目安 of 15分目安: after a duration, a word that keeps it one (tenths_words.tsv)
    alternative_marks: frozenset[str]  # か, または: the code after one is an alternative, no code (rule 1)
    tips: re.Pattern  # POINT, コツ: a tips line
    sheets: dict[str, str]  # word -> sheet | cloth | fabric | mould
    grips: frozenset[str]  # V headwords that, with a hand tool, hold for the next operation (挟む)
    result_verbs: dict[str, str]  # V headword -> the operation whose result it names (戻す -> marinate)
    portion_verbs: dict[str, str]  # V headword without する -> the operation it portions for (等分 -> shape)
    chain_restatements: dict[str, str]  # V headword -> the operation it restates in a て-chain (加熱する -> heat)
    facing_nouns: frozenset[str]  # 下, 上: 皮目を下にして (which side faces where) is a manner of the next verb
    food_parts: frozenset[str]  # 皮目, 軸: parts of a food (皮目から入れる: the side first, not an object)
    object_senses: dict[str, frozenset[str]]  # V headword -> objects that give it another sense (時間をかける)
    group_mark_neighbours: frozenset[str]  # ☆を, 鍋に☆の: a mark with one of these beside it is a group mark


@functools.lru_cache(maxsize=1)
def _rules() -> _Rules:
    book = default_phrases()
    removed = book["removed"]
    endings = book["clause_endings"]
    comments = book["comments"]
    not_procedure = book["not_procedure"]
    return _Rules(
        removed_by={op: frozenset(removed.patterns(op)) for op in TABLE_MEANINGS["removed"]},
        time_nouns=frozenset(endings.patterns("time")),
        kept_nouns=frozenset(endings.patterns("kept")),
        reason_particles=frozenset(endings.patterns("reason")),
        purpose_nouns=frozenset(endings.patterns("purpose")),
        comment_words=frozenset(endings.patterns("comment")),
        modifier_prefixes=endings.patterns("modifier"),
        nominal_endings=frozenset(endings.patterns("nominal")),
        proportion_words=frozenset(endings.patterns("proportion")),
        degree_words=frozenset(endings.patterns("degree")),
        auxiliary_verbs=frozenset(book["auxiliary_verbs"].patterns()),
        evaluations=book["evaluations"].patterns(),
        conditionals=book["conditionals"],
        conditional_starts=frozenset(row.pattern[:1] for row in book["conditionals"].rows),
        comment_endings=comments.ending_pattern("ending"),
        comment_anywhere=re.compile(comments.alternation("anywhere")),
        decisive_comment=comments.ending_pattern("decisive"),
        sufficient=comments.ending_pattern("sufficient"),
        break_marks=frozenset(book["sentence_breaks"].patterns("break")),
        not_procedure_start=re.compile(rf"^(?:{not_procedure.alternation('start')})"),
        not_procedure_end=re.compile(rf"(?:{not_procedure.alternation('end')})(?:です|[{re.escape(CLOSING_MARKS)}])*$"),
        make_dish=not_procedure.ending_pattern("dish"),
        reference=re.compile(book["references"].alternation()),
        intransitive={r.pattern: r.meaning for r in book["intransitive_verbs"].rows},
        word_durations=frozenset(book["word_durations"].patterns()),
        duration_tails=tuple(pattern.removeprefix("分") for pattern in book["tenths_words"].patterns("minutes")),
        word_counts=frozenset(book["word_counts"].patterns()),
        alternative_marks=frozenset(book["alternative_marks"].patterns()),
        tips=re.compile(rf"^(?:{book['tips'].alternation()})(?![A-Za-z\u3040-\u30ff\u4e00-\u9fff])"),
        sheets={r.pattern: r.meaning for r in book["sheets"].rows},
        grips=frozenset(book["grips"].patterns()),
        result_verbs={r.pattern: r.meaning for r in book["result_verbs"].rows},
        portion_verbs={r.pattern: r.meaning for r in book["portion_verbs"].rows},
        chain_restatements={r.pattern: r.meaning for r in book["chain_restatements"].rows},
        facing_nouns=frozenset(book["orientations"].patterns("facing")),
        food_parts=frozenset(book["food_parts"].patterns("part")),
        object_senses={verb: frozenset(r.pattern for r in book["object_senses"].rows if r.meaning == verb)
                       for verb in {r.meaning for r in book["object_senses"].rows}},
        group_mark_neighbours=frozenset(book["group_mark_neighbours"].patterns()),
    )


@dataclass
class _Draft:
    entry: VocabEntry | None
    operation: str
    codes: list[Code]
    verb_item: Item | None
    complemented: bool = False
    conditional: bool = False
    commentary: bool = False
    position: int = 0
    ending: str = ""
    own_ending: str = ""  # the ending of the draft's own verb, kept when a restatement merges into it
    verb_start: int = -1  # character offset of the verb in the sentence
    topics: tuple = ()  # (code start, item index) of foods marked with は (鶏肉は…、玉ねぎは…)
    segments: tuple = ()  # (first, end) character spans of parallel を-phrases with their own S (Xを4分、Yを2分)
    result_of: bool = False  # a relative clause of an intransitive result verb (ゆで上がったパスタ): rule 14
    relative: bool = False  # a relative clause of an operation (切った玉ねぎ): rule 12, restating per rule 13


@dataclass
class _ClauseState:
    """What sequencing one sentence carries from item to item."""

    items: list[Item]
    text: str
    morphemes: tuple = ()
    drafts: list[_Draft] = field(default_factory=list)
    pending: list[tuple[int, Code]] = field(default_factory=list)  # (item index, code) of the open clause
    carried: list[Code] = field(default_factory=list)  # E/U/T/C/S of clauses without an operation (rule 5)
    clause_start: int = 0  # item index where the open clause starts
    relative_anchor: int = -1  # item index of the last relative clause's head
    conditional: str | bool = False  # "sentence", "clause" or False (see _conditional_marker)
    conditional_seen: bool = False
    had_verbs: bool = False
    skip_until: int = -1  # items before this index were consumed by a compound verb
    hypothetical_upto: int = 0  # drafts before this index lie in a hypothetical clause (酸味をとばすことで)
    hypothetical_seen: bool = False  # a verb closed a と/ば/ことで clause (ひだを作ると…決まります)
    state_subjects: list[Item] = field(default_factory=list)  # が-subjects of the state clause just closed (アクが出たら)
    commentary: bool | None = None  # _commentary_predicate of the sentence, once asked


@dataclass(frozen=True)
class SentenceTasks:
    tasks: tuple[Task, ...]
    conditional: bool  # every task lies under a conditional (お好みで, もし...)
    commentary: bool  # the sentence's predicate is commentary (〜ても美味しい, 〜らしい)
    had_verbs: bool  # any verb at all (an operation or another)
    flat: tuple[Code, ...]
    codes_found: bool
    opening_restatement: str = ""  # operation of a first task from a temporal clause (rule 13: バターが溶けたら)
    opening_relative: bool = False  # that first task is a relative clause (肉を切ったまな板): its foods must match


# The values each sentence makes, built as their dataclasses' __init__ would, at a third of the cost (fastvalues.py).
_code, _task, _sentence_tasks = builder(Code), builder(Task), builder(SentenceTasks)


class Sequencer:
    def __init__(self, vocabulary: Vocabulary):
        self.vocabulary = vocabulary
        self._complements: dict[CodeType, VocabEntry] = {}
        for entry in vocabulary.entries(CodeType.V):
            for kind in filter(None, entry.attribute("complements").split(",")):
                self._complements.setdefault(CodeType(kind.strip()), entry)
        units = [form for e in vocabulary.entries(CodeType.S) if e.attribute("kind") == "duration"
                 for form in (e.word, *e.variants)]
        alternatives = "|".join(re.escape(u) for u in sorted(units, key=len, reverse=True)) or "(?!)"
        self._duration_units = re.compile(rf"^\d.*(?:{alternatives})半?$")
        counts = [form for e in vocabulary.entries(CodeType.S) if e.attribute("kind") == "count"
                  for form in (e.word, *e.variants) if form != "-"]
        self._count_units = re.compile(rf"^\d.*(?:{'|'.join(re.escape(u) for u in counts) or '(?!)'})$")
        # Per-row answers read for every verb and S code, made once from the tables: the first V row of each
        # operation without a condition (what _operation_entry names), and per S id its kind and its `ops`
        # as (excluded, allowed) operations.
        self._plain_row_of: dict[str, VocabEntry] = {}
        for entry in vocabulary.entries(CodeType.V):
            if not entry.attribute("when"):
                self._plain_row_of.setdefault(entry.attribute("operation"), entry)
        self._depends_of: dict[tuple, frozenset[str]] = {}  # a V row's attributes -> its depends, parsed once
        self._s_kind: dict[int, str] = {}
        self._s_ops: dict[int, tuple[frozenset[str], frozenset[str]]] = {}
        for entry in vocabulary.entries(CodeType.S):
            ops = [o.strip() for o in entry.attribute("ops").split(",") if o.strip()]
            self._s_kind[entry.id] = entry.attribute("kind")
            self._s_ops[entry.id] = (frozenset(o[1:] for o in ops if o.startswith("!")),
                                     frozenset(o for o in ops if not o.startswith("!")))

    # ------------------------------------------------------------------

    def sequence(self, sentence: SentenceCodes) -> SentenceTasks:
        """One sentence's items -> its tasks, in text order (spec section 3a)."""
        state = _ClauseState(items=list(sentence.items), text=sentence.text, morphemes=sentence.morphemes)
        starts = _rules().conditional_starts
        for index, item in enumerate(state.items):
            if index < state.skip_until:
                continue
            surface = item.surface
            # _conditional_marker answers "" for most items: the ones it could answer otherwise, by kind and text
            might_mark = item.kind not in _NEVER_MARKERS and (not surface or surface[0] in starts or
                                                             surface in _OTHER_MARKERS or
                                                             surface.endswith(_MARKER_ENDINGS))
            scope = _conditional_marker(state.items, index, state.text) if might_mark else ""
            if scope:
                if scope == "sentence":
                    _condition_clause_drafts(state, index)  # 温め直す場合は: its own clause is the condition
                    # 肉が煮汁から出てしまうようなら水を足す: the foods of the condition are a state described,
                    # not the objects of the action after it (rule 2b); its other codes move on (rule 5).
                    state.pending = [(i, c) for i, c in state.pending if c.type not in FOOD or i >= index]
                elif scope == "framing":
                    scope = "sentence"  # セロリがあれば、…: the food whose presence is asked is what is acted on
                if state.conditional != "sentence":
                    state.conditional = scope
                state.conditional_seen = True
            if item.kind is ItemKind.CODE:
                self._on_code(state, index, item)
            elif item.kind in (ItemKind.OPERATION, ItemKind.VERB):
                self._on_verb(state, index, item)
        self._on_trailing_codes(state, sentence)
        return self._result(state, sentence)

    # -- handlers, one per item kind or situation ---------------------------

    def _on_code(self, state: _ClauseState, index: int, item: Item) -> None:
        """A code joins the open clause; 油を熱したフライパン is a heat task of its own (rule 5)."""
        items = state.items
        heated = item.codes[0].type == CodeType.C and item.codes[0].word == "heated"
        if heated and any(c.type in FOOD and c.role == Role.OBJECT for _, c in state.pending) and \
                index + 1 < len(items) and items[index + 1].kind is ItemKind.CODE:
            head = items[index + 1]
            own = [c for i, c in state.pending if i > state.relative_anchor]
            state.drafts.append(_Draft(self._heat_entry(), "heat", own + list(head.codes), item,
                                       conditional=state.conditional, position=index))
            state.pending = [(i, c) for i, c in state.pending if i <= state.relative_anchor]
            state.relative_anchor = index + 1  # the cookware itself stays for the main clause
            return
        if item.particle == "より" and item.codes[0].type in (CodeType.E, CodeType.U, CodeType.T):
            return  # フライパンよりひと回り大きい皿: a comparison names no cookware of the task
        following = items[index + 1] if index + 1 < len(items) else None
        if following is not None and following.surface.startswith("目") and \
                not following.surface.startswith(_rules().duration_tails) and item.codes[0].type == CodeType.S:
            return  # 2回目, 3枚目: an ordinal, not a count (15分目安: a duration, tenths_words.tsv's minutes rows)
        if self._is_adverb(item.codes[0]) and following is not None and following.kind is ItemKind.PARTICLE and \
                following.surface == "の" and index + 2 < len(items) and items[index + 2].kind is ItemKind.CODE and \
                all(c.type in FOOD for c in items[index + 2].codes):
            return  # ひたひたの水: how much of the food, a quantity (rule 7), not a manner of the operation
        if item.via == "part" and index >= 2 and items[index - 1].kind is ItemKind.PARTICLE and \
                items[index - 1].surface == "の" and items[index - 2].kind is ItemKind.CODE and \
                all(c.type in FOOD for c in items[index - 2].codes):
            return  # チンゲン菜の茎 (vocab/phrases/food_parts.tsv): one food, named by the food before の
        if self._offered_alternative(items, index):
            return  # 肉たたきかめん棒で: one tool, the first named (vocab/phrases/alternative_marks.tsv)
        state.pending.extend((index, code) for code in item.codes)

    @staticmethod
    def _offered_alternative(items: list[Item], index: int) -> bool:
        """Whether the thing at ``index`` follows か/または (one or two tokens: また|は; an optional 、 before it) right
        after a thing of the same kind (both cookware or tools, both foods): the alternative to that thing, which
        spec 3a rule 1 codes not (as it does (または…) in brackets).  Numbers and heat are no things: 71度以上で3分、
        もしくは75度以上で1分 offers two conditions, both coded (gold ../shared/recipes puripuri-1 step 5)."""
        kind = next((k for k in _ALTERNATIVE_KINDS if items[index].codes and
                     all(c.type in k for c in items[index].codes)), None)
        if kind is None:
            return False
        for width in (1, 2):
            mark = index - width
            if mark < 1 or any(items[k].kind is ItemKind.PUNCTUATION for k in range(mark, index)) or \
                    "".join(items[k].surface for k in range(mark, index)) not in _rules().alternative_marks:
                continue
            first = mark - 1
            if first >= 1 and items[first].kind is ItemKind.PUNCTUATION and items[first].surface in ("、", ","):
                first -= 1
            named = items[first]
            return named.kind is ItemKind.CODE and bool(named.codes) and \
                named.particle in ("", "、", ",", items[mark].surface) and all(c.type in kind for c in named.codes)
        return False

    def _on_verb(self, state: _ClauseState, index: int, item: Item) -> None:
        """A verb closes a clause: as a relative clause, an operation, or another verb (rules 2-5)."""
        items = state.items
        state.had_verbs = True
        verb_index = index
        if _first_verb_of_compound(items, index):
            verb_index = index + 1  # 溶かし入れる, ふり入れる: the first verb is the operation (rule 4)
            state.skip_until = index + 2
        if _cut_style_before_verb(items, index):
            return  # 4等分に切る, 薄切りに切る: the noun names how the next verb cuts
        if item.kind is ItemKind.VERB and self._after_portion_count(items, index):
            return  # 2回に分けて加える: the verb only says how the next one is done
        if item.kind is ItemKind.VERB and self._facing_phrase(state, index):
            return  # なすを皮目を下にして並べる: which side faces down; なす is the next verb's object
        if item.kind is ItemKind.OPERATION:
            # 鶏肉を皮目から入れる: a part of the food marked から says which side goes first; it is no object
            state.pending = [(i, c) for i, c in state.pending
                             if not (items[i].particle == "から" and c.type is CodeType.F and c.ref is None and
                                     c.word in _rules().food_parts)]
        ending, end_index = _ending(items, verb_index)
        state.hypothetical_seen = state.hypothetical_seen or ending == "hypothetical"
        if ending == "modifier":
            # 食べやすい大きさ: the verb only describes a noun; an adverb right before it (ひたひたになるぐらいの水,
            # カリッとなる程度) is that description's, not a manner of an operation (rule 11)
            state.pending = [(i, c) for i, c in state.pending if not (
                self._is_adverb(c) and _right_before(items, i, index))]
            return
        entry, other_sense = None, False
        if item.kind is ItemKind.OPERATION and ending not in ("negative", "purpose", "time", "comment", "nominal", "kept"):
            entry = self._resolve(item, items, state.clause_start, index, state.pending, state.carried,
                                  state.state_subjects)
            if entry is not None and self._in_other_sense(entry, items[state.clause_start:index]):
                entry, other_sense = None, True  # 時間をかける: not pour (vocab/phrases/object_senses.tsv)
            has_subject = any(m.surface == "が" and m.pos1 == "助詞" for m in state.morphemes[item.first:item.last])
            if entry is not None and has_subject and ending in ("connective", "final", "hypothetical"):
                entry = None  # 焼き色がつき、はがれやすくなる: a state described, a task only as 〜たら/〜まで (rules 3, 14)
        elif item.kind is ItemKind.VERB and (ending in ("temporal", "relative") or (
                ending == "connective" and index + 1 < len(items) and items[index + 1].surface in ("て", "で") and
                any(items[i].particle == "が" for i, _ in state.pending))) and \
                not (ending == "relative" and (item.conj_form.startswith("連体形") or
                                               index + 1 < len(items) and items[index + 1].surface in ("て", "で"))):
            # チーズが溶けたら, バターが溶けて…たら, 冷えた牛乳: rule 14; a non-past or progressive relative clause
            # (一番冷えるところ, バターが溶ける温度, 沸いている湯) describes its head noun and reports no operation
            entry = self._intransitive_entry(state, item)
        if ending == "relative":
            self._on_relative_clause(state, index, item, entry, end_index)
            return
        survivors: list[tuple[int, Code]] = []
        if entry is not None and self._grips_for_the_next(state, index, entry, ending):
            # トングで肉を挟んで裏返す: holding with a hand tool is part of the next operation; the tool and
            # the object move on to it.
            state.carried.extend(c for _, c in state.pending if c.type not in FOOD)
            survivors = [(i, c) for i, c in state.pending if c.type in FOOD]
        elif entry is not None:
            self._on_operation(state, index, item, entry, ending)
            state.state_subjects = []
        else:
            if ending == "nominal" or ending == "hypothetical" and not _clause_has_subject(state, index):
                # ルウを足してカレーにするのもアリ (the chain before a nominalised clause is what a remark is about),
                # 加熱して酸味をとばすことで…出ます (the means of a consequence): explanations unless an
                # instruction follows.
                state.hypothetical_upto = len(state.drafts)
            if ending == "reason":
                # ぐらぐら沸騰させると豆乳が分離するから、…: the hypothetical acts before a consequence given as
                # a reason explain it; they are no instructions (the act after the reason is).
                for draft in reversed(state.drafts):
                    if draft.ending != "hypothetical":
                        break
                    draft.commentary = True
            subjects = [items[k] for k in range(state.clause_start, index) if items[k].kind is not ItemKind.PARTICLE and
                        (items[k].particle == "が" or k + 1 < index and items[k + 1].surface == "が")]
            simultaneous = any(items[k].surface == "ながら" for k in range(index + 1, min(end_index + 1, len(items))))
            survivors = self._on_other_verb(state, item, ending, _clause_has_subject(state, index), other_sense,
                                            simultaneous)
            if _manner_keeps_its_object(items, index, state.morphemes, ending, end_index):
                # 白身を切るように溶く, 卵をくずさないように混ぜる, ご飯を押さえつけるように、卵とご飯を混ぜる: the
                # を-object of a manner clause is the image's or what not to harm, not the main verb's object
                adverbs = {i for i, c in state.pending if c.type is CodeType.S}
                survivors = [(i, c) for i, c in survivors if not (
                    items[i].particle == "を" and i >= state.clause_start and
                    all(items[k].kind in (ItemKind.PARTICLE, ItemKind.WORD) or k in adverbs for k in range(i + 1, index)))]
            if item.kind is ItemKind.VERB and ending == "connective" and not subjects:
                # ふたを少しずらしてのせる: the を-object of an unlisted verb chained before an operation is what
                # that operation acts on too; it chooses the operation's row (のせる with 蓋 is cover), as a state's
                # subject does (rule 2b: the unlisted verb itself gives no task)
                subjects = [items[k] for k in range(state.clause_start, index) if items[k].kind is not ItemKind.PARTICLE
                            and (items[k].particle == "を" or k + 1 < index and items[k + 1].surface == "を")]
            # 背ワタがあれば取る: the subject of a hypothetical (〜があれば) is what the clause after it acts on, as
            # a temporal clause's (アクが出たら取る)
            state.state_subjects = subjects if ending in ("temporal", "connective", "hypothetical") else []
        state.pending = survivors
        state.clause_start = end_index
        state.relative_anchor = -1

    def _grips_for_the_next(self, state: _ClauseState, index: int, entry: VocabEntry, ending: str) -> bool:
        """挟む, つまむ (vocab/phrases/grips.tsv) with a hand tool of their clause (トングで, 菜箸で), in a chain
        before another operation: a grip, not the operation the verb names alone (パンにハムを挟む: wrap)."""
        if ending != "connective" or entry.word not in _rules().grips:
            return False
        with_tool = any(c.type == CodeType.T and state.items[i].particle == "で" for i, c in state.pending) or \
            any(c.type == CodeType.T for c in state.carried)
        return with_tool and any(later.kind is ItemKind.OPERATION for later in state.items[index + 1:])

    def _on_relative_clause(self, state: _ClauseState, index: int, item: Item, entry: VocabEntry | None,
                            end_index: int) -> None:
        """切った玉ねぎ: the clause's own codes and its head noun make a task; the head stays (rule 12)."""
        items = state.items
        head = items[end_index] if end_index < len(items) else None
        own = [(i, c) for i, c in state.pending if i > state.relative_anchor]
        if entry is not None:
            depends = self._depends(entry)
            takes_target = bool(depends & {"E", "U"})
            # A relative clause holds its own object, tool and destination, not a food coordinated
            # with its head (コーンと[水気を切った]ツナ) nor a destination it cannot take
            # ([豆腐の上に] 刻んだねぎ).
            # A list of objects (酢、しょうゆ、ラー油を[合わせた]たれ) is the clause's own: a coordinated food
            # belongs to it when the list ends in a を-marked food of the clause.
            # A topic (ほうれん草は[塩を入れた]湯でゆでる) and a を-object before the clause's own を-object
            # (豆腐を[塩を入れた]湯でゆでる) are the main verb's, when one follows: は marks nothing inside a
            # relative clause, and a clause has one を-object.
            listed = _coordinated_with_object(items, own)
            main_follows = any(later.kind is ItemKind.OPERATION for later in items[end_index:])
            last_object = max((i for i, _ in own if items[i].particle == "を"), default=-1)
            taken = [(i, c) for i, c in own
                     if (c.type.value in depends or c.type == CodeType.S)
                     and (items[i].particle not in _COORDINATING or i in listed)
                     and not (main_follows and (items[i].particle == "は" or
                                                items[i].particle == "を" and i < last_object))
                     and not (c.role == Role.TARGET and c.type in FOOD and not takes_target)]
            codes = [c for _, c in taken] + list(item.codes) + \
                (list(head.codes) if head is not None and head.kind is ItemKind.CODE else [])
            # ゆで上がったスパゲッティ: an intransitive result verb reports its operation like 〜たら (rule 14);
            # right after that operation it restates it (rule 13, webstyle7 NOTES 9)
            result_of = item.kind is ItemKind.VERB
            state.drafts.append(_Draft(entry, entry.attribute("operation"), codes, item,
                                       conditional=bool(state.conditional), position=index,
                                       ending="temporal" if result_of else "", result_of=result_of,
                                       relative=not result_of))
            state.pending = [(i, c) for i, c in state.pending if (i, c) not in taken]
        else:
            # A state or other verb modifying a noun (焼き色のついた肉): its subject is not coded.
            subject = [(i, c) for i, c in own if items[i].particle in ("が", "の")]
            state.carried.extend(c for _, c in subject if c.type in _CARRIED)
            # Rule 11: its adverbs (ぷくっとふくらんだところ) qualify the state, not an operation.
            adverbs = [(i, c) for i, c in own if self._is_adverb(c)]
            state.pending = [(i, c) for i, c in state.pending if (i, c) not in subject and (i, c) not in adverbs]
        state.relative_anchor = end_index

    def _on_operation(self, state: _ClauseState, index: int, item: Item, entry: VocabEntry, ending: str) -> None:
        """An operation verb: a task with the carried codes and the clause's own (rules 2, 5)."""
        items = state.items
        self._duration_after_chain(state)
        # 器に玉ねぎを切って盛る: a destination of an operation that takes none (cut depends on no E or U)
        # belongs to the next verb of the chain (rule 5).
        depends = self._depends(entry)
        moved = [(i, c) for i, c in state.pending if c.type in (CodeType.E, CodeType.U) and
                 not depends & {"E", "U"} and items[i].particle in ("に", "へ") and
                 any(later.kind is ItemKind.OPERATION for later in items[index + 1:])]
        codes = state.carried + [c for i, c in state.pending if (i, c) not in moved] + list(item.codes)
        topics = tuple((c.start, i) for i, c in state.pending if items[i].particle == "は" and c.type in FOOD)
        if topics and _elided_before_topics(items, state.clause_start, min(i for _, i in topics)):
            # マッシュルームは石づきを取って[半分に、]にんにくはみじん切りにする: the elided verb of the first
            # phrase, whose food the clause before took, is this operation too (rule 4).
            state.drafts.append(_Draft(entry, entry.attribute("operation"), [], item,
                                       conditional=bool(state.conditional), position=index, ending=ending))
        # 〜かけても美味しい: the verb before the evaluation is no action.
        state.drafts.append(_Draft(entry, entry.attribute("operation"), codes, item,
                                   conditional=bool(state.conditional), commentary=ending == "comment",
                                   position=index, ending=ending, topics=topics,
                                   segments=self._parallel_object_phrases(state, index)))
        state.carried = [c for _, c in moved]
        following = items[index + 1] if index + 1 < len(items) else None
        in_noun_phrase = item.noun_like and following is not None and following.kind is ItemKind.PARTICLE and \
            following.surface in _NOUN_PHRASE_PARTICLES  # お好みでしょうがのせん切りをのせる: a food, not a clause
        if state.conditional == "clause" and not in_noun_phrase:
            state.conditional = False  # お好みで, あれば: the option covers its own clause only

    def _duration_after_chain(self, state: _ClauseState) -> None:
        """「加えて2分、…のせる」: a verbless duration set off by 、 right after a て-form operation is how long
        that operation goes on (its elided verb, rule 4); it moves from the open clause to that task."""
        items, drafts = state.items, state.drafts
        if not drafts or drafts[-1].ending != "connective" or drafts[-1].verb_item is None:
            return
        first = state.clause_start
        for i, code in state.pending:
            if i != first or not self._is_duration(code):
                continue
            after = i + 1
            if items[i].particle in ("ほど", "くらい", "ぐらい") and after < len(items) and \
                    items[after].kind is ItemKind.PARTICLE:
                after += 1  # 2分ほど、
            if items[i].particle == "、" or after < len(items) and items[after].kind is ItemKind.PUNCTUATION and \
                    items[after].surface in ("、", ","):
                drafts[-1].codes.append(code)
                state.pending = [(k, c) for k, c in state.pending if (k, c) != (i, code)]
            return

    def _on_other_verb(self, state: _ClauseState, item: Item, ending: str,
                       has_subject: bool = False, other_sense: bool = False,
                       simultaneous: bool = False) -> list[tuple[int, Code]]:
        """Not an operation, or a state clause: foods are not coded; the rest moves on (rules 2b, 5).

        An object written before a state clause with its own subject (②を[色が変わるまで]炒める) belongs
        to the verb after that clause: the を-marked foods are returned to stay pending.
        """
        items = state.items
        if ending == "kept":  # ラップをしたまま: the sheet stays where it is; the clause names nothing the next act
            # uses but a topic (キャベツは芯をつけたまま切る) or a を-food before its own を-object (キャベツを芯を
            # つけたまま切る: a clause has one を-object), or a を-food before the clause's own subject (枝豆を[塩が
            # ついたまま]入れる: the state is the subject's)
            return [(i, c) for i, c in state.pending if c.type in FOOD and (items[i].particle == "は" or
                    items[i].particle == "を" and (_later_object(items, i, item.first) or
                                                  _subject_before(items, i, item.first)))]
        own_subject = any(items[i].particle == "が" for i, _ in state.pending)
        intransitive = item.kind is ItemKind.VERB or (item.first < len(state.morphemes) and
                                                      state.morphemes[item.first].key in _rules().intransitive)
        # 玉ねぎは根元を残して…切る, 薄力粉とベーキングパウダーはふるってから入れる: a topic (with the foods listed
        # before it) is the next operation's
        topic_list = _coordinated_with_object(items, state.pending, "は")
        # 卵は黄身と白身に分けて、それぞれ…: a topic divided into parts listed with と…に is those parts now, not the
        # whole the next operation acts on (しいたけは軸に沿って切る names one part: no division)
        divided = any(c.type in FOOD and items[i].particle == "に" and i > 0 and items[i - 1].kind is ItemKind.PARTICLE
                      and items[i - 1].surface == "と" for i, c in state.pending)
        survivors = [(i, c) for i, c in state.pending if c.type in FOOD and (items[i].particle == "は" or i in topic_list)
                     and (item.kind is ItemKind.VERB or other_sense) and ending == "connective" and
                     not (divided and item.kind is ItemKind.VERB)]
        if ending == "reason":  # 卵は焦げやすいので、弱火で焼く: a topic is the main clause's too; a が-subject is not
            survivors += [(i, c) for i, c in state.pending if c.type in FOOD and items[i].particle == "は"]
        elif ending == "time" and not (own_subject or intransitive):
            # 片栗粉は加える直前に混ぜ直す: a topic is the main clause's too; the time clause's own を-object (肉を焼く
            # 前に塩をふる) is not
            survivors += [(i, c) for i, c in state.pending if c.type in FOOD and items[i].particle == "は"]
        if ending in ("until", "time", "negative") and (own_subject or intransitive):
            # バナナはフォークで[なめらかになるまで]つぶす, 塩を入れた湯で[色が変わるまで]ゆでる: a topic and a medium
            # (で) are the main verb's too; a state clause holds neither
            survivors += [(i, c) for i, c in state.pending if c.type in FOOD and items[i].particle in ("を", "は", "で")]
        elif simultaneous and not own_subject and item.kind is ItemKind.VERB:
            # 牛乳を菜箸に伝わせながら回し入れる, 肉をヘラで押さえながら焼く: a manner of the main action, done
            # to the same food; the food is the main verb's object.
            survivors += [(i, c) for i, c in state.pending if c.type in FOOD and _marked_object(items, i)]
        elif ending == "purpose":  # 白身を切るように混ぜる, ご飯の上にすべらせるようにのせる: the main verb's
            survivors += [(i, c) for i, c in state.pending if c.type in FOOD and (i, c) not in survivors]
        elif ending == "connective" and item.kind is ItemKind.VERB:
            # しゅうまいを間隔をあけて並べる: a clause has one を-object, so a を-food before the verb's own
            # を-object (間隔を) is the object of the operation after it.
            survivors += [(i, c) for i, c in state.pending if c.type in FOOD and items[i].particle == "を" and
                          _later_object(items, i, item.first)]
        # Rule 11: adverbs inside a state clause (ふんわりするまで, 色がさっと変わったら) are not coded; those of an
        # action in no table (ヘラでぎゅっと押しつけながら焼く) move on with its tools (rule 2b).
        state_clause = own_subject or has_subject or ending in ("until", "temporal", "time", "negative", "purpose") or \
            _makes_a_state(state.morphemes, item.first)
        # 鍋のふちに泡が出て, フライパンの温度が下がったら: cookware qualifying a noun of a state only locates it
        located = {(i, c) for i, c in state.pending if c.type in (CodeType.E, CodeType.U) and
                   _qualifies_a_noun(items, i)} if state_clause else set()
        state.carried.extend(c for i, c in state.pending if (i, c) not in survivors and (i, c) not in located and
                             (c.type in _CARRIED or
                             (c.type == CodeType.S and (not state_clause or not self._is_adverb(c)))))
        return survivors

    def _intransitive_entry(self, state: _ClauseState, item: Item) -> VocabEntry | None:
        """The V row of the operation an intransitive verb's temporal clause reports (溶けたら -> dissolve)."""
        morphemes = state.morphemes
        if item.first >= len(morphemes):
            return None
        operation = _rules().intransitive.get(morphemes[item.first].key)
        if operation is None and morphemes[item.first].key == "為る":
            # ふつふつしてきたら, フツフツとしてきたら: a sound word with する is the intransitive verb (the table
            # lists the word); the word is the verb, no manner of it.
            word = item.first - 1
            if word > 0 and morphemes[word].surface == "と" and morphemes[word].pos1 == "助詞":
                word -= 1
            operation = _rules().intransitive.get(morphemes[word].key) if word >= 0 else None
            if operation is not None:
                start = morphemes[word].start
                state.pending = [(i, c) for i, c in state.pending if not (c.type is CodeType.S and c.start == start)]
        return self._operation_entry(operation) if operation else None

    def _on_trailing_codes(self, state: _ClauseState, sentence: SentenceCodes) -> None:
        """Codes after the last verb join its task, or make a complemented one (「◎の調味料を。」 -> add)."""
        trailing = [c for _, c in state.pending]
        if not trailing:
            return
        items = state.items
        foods = [c for c in trailing if c.type in FOOD]
        rest = [c for c in trailing if c.type not in FOOD]
        predicate = state.had_verbs or any(sentence.morphemes[i.first].pos1 == "形容詞" for i in items
                                           if i.kind is ItemKind.WORD) or _sentence_is_commentary(state)
        left_out = self._left_out_verb(state)
        if left_out:
            # 焼いたらお皿へ。, ふたして強火。: a container marked へ/に or a heat level ends the sentence with its verb
            # left out; the thing moves there, or the heat is set (a complemented transfer or heat, spec section 2's V')
            entry = self._operation_entry(left_out)
            state.drafts.append(_Draft(entry, left_out, state.carried + trailing, None, complemented=True,
                                       conditional=state.conditional, position=len(items)))
        elif state.drafts and not foods:
            state.drafts[-1].codes.extend(state.carried + rest)
        elif not predicate and (foods or (not state.drafts and trailing)):
            complement = self._complement(trailing)
            if complement is not None:
                state.drafts.append(_Draft(complement, complement.attribute("operation"), state.carried + trailing,
                                           None, complemented=True, conditional=state.conditional,
                                           position=len(items)))

    @staticmethod
    def _left_out_verb(state: _ClauseState) -> str:
        """The operation of a sentence that ends, after its last verb, on one container marked へ or に (お皿へ！,
        器に。: transfer) or on one heat level alone (ふたして強火。: heat), nothing after it but closing marks;
        else ""."""
        items, pending = state.items, state.pending
        if not state.had_verbs or len(pending) != 1:
            return ""
        index, code = pending[0]
        if code.type in (CodeType.E, CodeType.U) and items[index].particle in ("へ", "に"):
            operation = "transfer"
        elif code.type is CodeType.C and not items[index].particle:
            operation = "heat"
        else:
            return ""
        rest = items[index + 1:]
        if rest and rest[0].kind is ItemKind.PARTICLE and rest[0].surface == items[index].particle:
            rest = rest[1:]
        return operation if all(i.kind is ItemKind.PUNCTUATION for i in rest) else ""

    def _result(self, state: _ClauseState, sentence: SentenceCodes) -> SentenceTasks:
        """Drop remarks, merge restatements (rule 2a) and finish each draft into tasks."""
        text = state.text
        # 煮ればOK, 蒸らせばよい: "doing this is enough" instructs the clause before it (vocab comments.tsv)
        sufficient = bool(_rules().sufficient.search(text))
        decisive = not sufficient and bool(_rules().decisive_comment.search(text))
        drafts = [] if decisive else state.drafts  # 〜と綺麗, 〜に注意, 〜ている
        remark_from = _remark_after_break(text) if decisive else -1
        if remark_from >= 0:
            # …完成☆混ぜすぎ注意！！: the remark after a casual break (☆, ♪, emoji) is its own; the instructions
            # before the break stay (vocab/phrases/sentence_breaks.tsv)
            drafts = [d for d in state.drafts if d.verb_item is not None and d.verb_item.first < len(sentence.morphemes)
                      and sentence.morphemes[d.verb_item.first].start < remark_from]
        # 広げれば…の完成, 切ると出来上がり: the consequence is the dish done, so the clause is the last instruction
        # …完成🎉 マヨは描くと映える: a consequence in the remark after a break explains nothing before the break
        explained = [] if sufficient or remark_from >= 0 or _rules().not_procedure_end.search(text) else \
            _explanation_drafts(drafts, state.hypothetical_upto)
        for draft in explained:
            draft.commentary = True
        for draft in drafts:
            if draft.verb_item is not None and draft.verb_item.first < len(sentence.morphemes):
                draft.verb_start = sentence.morphemes[draft.verb_item.first].start
        drafts = _merge_restatements([d for d in drafts if not d.commentary])
        tasks = [task for draft in drafts for task in self._finish(draft)]
        all_conditional = bool(drafts) and all(d.conditional for d in drafts)
        # 〜と/〜ば/〜ことで…(結果): a consequence explained, with no instruction left, is a remark.
        commentary = _sentence_is_commentary(state) or decisive or bool(explained) or \
            (not drafts and state.hypothetical_seen)
        commentary = commentary and not (sufficient and tasks)
        first = drafts[0] if drafts else None
        # the first clause's own ending: ししとうも焼いて、焼けたら is an instruction its temporal clause restates
        own = first.own_ending or first.ending if first is not None else ""
        opening = first.operation if first is not None and not first.complemented and (
            own == "temporal" or first.relative or own == "connective" and first.verb_item is not None and
            first.verb_item.kind is ItemKind.VERB) else ""  # バターが溶けて…たら: an intransitive restating
        return _sentence_tasks(tasks=tuple(tasks),
                               conditional=all_conditional or (not drafts and state.conditional_seen),
                               commentary=commentary, had_verbs=state.had_verbs, flat=self.flat(tasks),
                               codes_found=bool(sentence.matches), opening_restatement=opening,
                               opening_relative=bool(opening) and first.relative)

    # ------------------------------------------------------------------

    def _heat_entry(self) -> VocabEntry:
        entry = self._operation_entry("heat")
        if entry is None:
            raise LookupError("the V table has no heat operation")
        return entry

    def _depends(self, entry: VocabEntry) -> frozenset[str]:
        """The code types a V row depends on (its `depends` column), parsed once per row's attributes."""
        found = self._depends_of.get(entry.attributes)
        if found is None:
            found = frozenset(filter(None, entry.attribute("depends").split(",")))
            self._depends_of[entry.attributes] = found
        return found

    def _operation_entry(self, operation: str) -> VocabEntry | None:
        """The first V row of ``operation`` (its headword names the task's verb)."""
        return self._plain_row_of.get(operation)

    def _is_adverb(self, code: Code) -> bool:
        if code.type != CodeType.S:
            return False
        if code.id < 0:  # inferred: an adverb UniDic tags as one, not a number or a word duration
            return not code.word[:1].isdigit() and code.word not in _rules().word_durations \
                and code.word not in _rules().word_counts
        kind = self._s_kind.get(code.id)
        if kind is None:
            self.vocabulary.entry(CodeType.S, code.id)  # an id no S row has: the KeyError it always gave
        return kind in _ADVERB_KINDS

    def _facing_phrase(self, state: _ClauseState, index: int) -> bool:
        """「(を) 下 に して」 (vocab/phrases/orientations.tsv) in a て-chain: which side of a food faces where.

        The side named with を right before the position noun (皮目, a food part) is dropped; every other
        pending code stays for the next verb."""
        items = state.items
        if index < 3 or index + 1 >= len(items) or items[index + 1].surface not in ("て", "で"):
            return False
        particle, position = items[index - 1], items[index - 2]
        if particle.surface != "に" or position.surface not in _rules().facing_nouns or \
                position.kind not in (ItemKind.WORD, ItemKind.CODE):
            return False
        side = index - 4 if items[index - 3].kind is ItemKind.PARTICLE else index - 3
        state.pending = [(i, c) for i, c in state.pending
                         if not (i == side and items[i].particle == "を" and c.word in _rules().food_parts)]
        return True

    def _after_portion_count(self, items: list[Item], index: int) -> bool:
        """A count with に right before the verb (2回に分けて): the verb is a manner of the next one."""
        previous = items[index - 2] if index >= 2 and items[index - 1].kind is ItemKind.PARTICLE else None
        return previous is not None and previous.kind is ItemKind.CODE and previous.particle == "に" and \
            any(c.type == CodeType.S and (self._count_units.search(c.word) or c.word in _rules().word_counts)
                for c in previous.codes)

    def _is_duration(self, code: Code) -> bool:
        """3分, 1〜2時間, 1分半, 一晩, しばらく: an S code naming a time span (rule 11)."""
        if code.type != CodeType.S:
            return False
        if code.word in _rules().word_durations:
            return True
        return bool(self._duration_units.search(code.word))

    def _complement(self, codes: list[Code]) -> VocabEntry | None:
        for kind in (CodeType.A, CodeType.F, CodeType.T, CodeType.S, CodeType.E, CodeType.U, CodeType.C):
            if any(c.type == kind for c in codes) and kind in self._complements:
                return self._complements[kind]
        return None

    def _resolve(self, item: Item, items: list[Item], clause_start: int, index: int,
                 pending: list[tuple[int, Code]], carried: list[Code],
                 state_subjects: list[Item] = ()) -> VocabEntry | None:
        """Pick the V row whose `when` conditions hold in this clause (rows with conditions first).

        A clause with no を-object of its own acts on the subject of the state clause before it: アクが出たら
        取る is 取る with アク (skim)."""
        clause = items[clause_start:index]
        # 皮がめくれたら氷水に取る: a clause with a destination of its own (に/へ) moves something there; the
        # subject of the state before it is no object it removes.
        if state_subjects and not any(i.particle == "を" or i.kind is ItemKind.PARTICLE and i.surface == "を" or
                                      i.kind is ItemKind.CODE and i.particle in ("に", "へ") for i in clause):
            clause = [dataclasses.replace(i, particle="を") for i in state_subjects] + clause
        codes = carried + [c for _, c in pending]
        conditional_rows = [e for e in item.entries if e.attribute("when")]
        plain_rows = [e for e in item.entries if not e.attribute("when")]
        for entry in conditional_rows:
            if all(self._holds(p.strip(), clause, codes, items, index) for p in entry.attribute("when").split(",")):
                return entry
        return plain_rows[0] if plain_rows else None

    @staticmethod
    def _in_other_sense(entry: VocabEntry, clause: list[Item]) -> bool:
        """Whether the clause's object (marked を, は or も, or the word right before the verb) is one that
        gives the verb ``entry`` another sense (spec 3a rule 15: 時間をかける is no pour)."""
        objects = _rules().object_senses.get(entry.word)
        if not objects:
            return False
        for k, item in enumerate(clause):
            following = clause[k + 1] if k + 1 < len(clause) else None
            marked = item.particle in ("を", "は", "も") or following is None or \
                following.kind is ItemKind.PARTICLE and following.surface in ("を", "は", "も")
            if marked and (item.surface in objects or any(c.word in objects for c in item.codes)):
                return True
        return False

    def _holds(self, predicate: str, clause: list[Item], codes: list[Code], items: list[Item], index: int) -> bool:
        name, _, argument = predicate.partition(":")
        if name in ("target", "source"):  # a に/へ phrase (where to), a から phrase (where from)
            marks = ("に", "へ") if name == "target" else ("から",)
            # (熱いうちに, 食べる直前に: a time, no place)
            return any(i.particle in marks for i in clause if i.kind is ItemKind.CODE) or \
                any(i.kind is ItemKind.PARTICLE and i.surface in marks and k > 0 and clause[k - 1].noun_like and
                    clause[k - 1].surface not in _rules().time_nouns for k, i in enumerate(clause))
        if name == "duration":
            return any(self._is_duration(c) for c in codes)
        if name == "object":
            words = set(argument.split("|"))
            spelled = _in_any_script(argument)  # a noun written in hiragana names the same object (へた, たね)
            # the を-object, or, in a clause with none, a topic (泡はすくい取る: は or も marks the object)
            marks = ("を",) if any(i.particle == "を" or i.kind is ItemKind.PARTICLE and i.surface == "を"
                                  for i in clause) else ("を", "は", "も")
            for k, i in enumerate(clause):
                nxt = clause[k + 1] if k + 1 < len(clause) else None
                marked = i.particle in marks or (nxt is not None and nxt.kind is ItemKind.PARTICLE and
                                                 nxt.surface in marks)
                if marked and (i.surface in words or any(c.word in words for c in i.codes) or
                               i.noun_like and i.surface in spelled or _names_part_with_its_food(i.surface, words)):
                    return True
            return False
        if name == "object-type":
            kinds = {CodeType(k) for k in argument.split("|")}
            return any(c.type in kinds and c.role == Role.OBJECT for c in codes)
        if name == "with":
            words = set(argument.split("|"))
            return any(c.word in words for c in codes)
        if name == "after":  # directly after the code, or after it and its に (180℃に上げる)
            back = 2 if index > 1 and items[index - 1].kind is ItemKind.PARTICLE and items[index - 1].surface == "に" \
                else 1
            previous = items[index - back] if index >= back else None
            # after:S is a temperature (180℃に上げる), never a duration (3分あげる is 揚げる written in kana)
            return previous is not None and previous.kind is ItemKind.CODE and \
                previous.codes[0].type.value == argument and not self._is_duration(previous.codes[0])
        return False

    def _finish(self, draft: _Draft) -> list[Task]:
        operation = draft.operation
        codes = sorted(draft.codes, key=lambda c: c.start)
        # One mention is one code: a word matched twice at the same place (しょうゆ of 「酢、しょうゆ、ラー油」
        # listed as an ingredient and again on a line of its own) is coded once.
        codes = [c for k, c in enumerate(codes)
                 if not any(o.start == c.start and o.type == c.type and o.word == c.word and o.ref == c.ref
                            for o in codes[:k])]
        # Rule 6: what drain, wipe and skim remove is not coded.
        removed = _rules().removed_by.get(operation, frozenset())
        codes = [c for c in codes if not (c.type in FOOD and (c.word in removed or c.surface in removed))]
        # S codes limited to some operations (vocab S `ops`).
        codes = [c for c in codes if self._s_allowed(c, operation)]
        # The paper's sorting rule 1: an adverb S written before an A or F (of the clause, before its verb) is
        # removed (もし塩を足すなら) -- for an adverb no table lists (inferred, id -1) only. An adverb of the S table is
        # of manner or degree, an S code wherever it stands (spec 3a rule 7: 薄くごま油を塗る, ときどき煮汁をかける;
        # webstyle/dev a13, webstyle7 h03, webstyle9 q01); what the rule kept out of those stays out by the spec's
        # own lines: an S word names the operations it qualifies (vocab/S.tsv ops: 適当に of a mix only), a
        # quantity is no S (ひたひたの水, _on_code) and an adverb of a clause describing a noun is not coded
        # (ひたひたになるぐらいの水, _on_verb).
        verb_start = draft.verb_start if draft.verb_start >= 0 else 1 << 30
        food_starts = [c.start for c in codes if c.type in FOOD and c.start < verb_start and c.role == Role.OBJECT]
        codes = [c for c in codes if not (self._is_adverb(c) and c.id < 0 and
                                          any(start > c.start for start in food_starts))]
        # A part of a food (皮目, 軸) as the place where the food itself is coded only locates on it:
        # さばは皮目に切り込みを入れる.
        parts = _rules().food_parts
        if any(c.type == CodeType.F and c.word not in parts for c in codes):
            codes = [c for c in codes if not (c.type == CodeType.F and c.word in parts and c.ref is None and
                                              c.role == Role.TARGET)]
        codes = [self._typed_by_use(c, operation) for c in codes]
        # heat_off names its heat change itself; so does a preheat verb.
        if operation in ("heat_off",):
            codes = [c for c in codes if not (c.type == CodeType.C and c.word == "off")]
        verb = None
        if draft.verb_item is not None and draft.entry is not None:
            verb = _code(CodeType.V, draft.entry.id, draft.entry.word, draft.verb_item.surface,
                         role=Role.OPERATION, start=max(draft.verb_start, 0))
        # Rule 4: a parallel construction with an elided verb gives one task per food (鶏肉は…、玉ねぎは…).
        phrases: dict[int, list[Code]] = {}  # item index -> its foods (a group mark is one phrase)
        starts = dict(draft.topics)
        for code in codes:
            if code.start in starts:
                phrases.setdefault(starts[code.start], []).append(code)
        if len(draft.segments) >= 2:
            inside = [[c for c in codes if first <= c.start < end] for first, end in draft.segments]
            shared = [c for c in codes if not any(c in part for part in inside)]
            return [_task(operation, tuple(sorted(part + shared, key=lambda c: c.start)), draft.complemented, verb)
                    for part in inside]
        if len(phrases) >= 2:
            topical = [c for foods in phrases.values() for c in foods]
            others = [c for c in codes if c not in topical]
            return [_task(operation, tuple(sorted(foods + others, key=lambda c: c.start)), draft.complemented, verb)
                    for foods in phrases.values()]
        return [_task(operation, tuple(codes), draft.complemented, verb)]

    def _parallel_object_phrases(self, state: _ClauseState, index: int) -> tuple:
        """にんじんを4分、いんげんを2分ほど茹でる: を-phrases set off by 、 that each carry their own S code are a
        parallel construction with an elided verb (rule 4): the character span of each phrase, else ()."""
        items = state.items
        objects = sorted({i for i, c in state.pending if c.type in FOOD and items[i].particle == "を"})
        if len(objects) < 2:
            return ()
        bounds = objects + [index]
        spans = []
        for k, first in enumerate(objects):
            stop = bounds[k + 1]
            comma = next((j for j in range(first + 1, stop) if items[j].kind is ItemKind.PUNCTUATION and
                          items[j].surface == "、"), None)
            end = comma if comma is not None else stop
            if (comma is None) != (k == len(objects) - 1) or \
                    not any(c.type == CodeType.S and first < i < end for i, c in state.pending):
                return ()
            spans.append((self._char_at(state, first), self._char_at(state, end)))
        return tuple(spans)

    @staticmethod
    def _char_at(state: _ClauseState, index: int) -> int:
        item = state.items[index]
        return state.morphemes[item.first].start if item.first < len(state.morphemes) else 1 << 30

    def _typed_by_use(self, code: Code, operation: str) -> Code:
        """Spec section 1: a sheet is U when it covers, wraps or lines, T when it is the tool (で) of another
        operation (アルミホイルでこそげる); a cloth is T (it wipes, blots or holds: キッチンペーパーで拭く, 豆腐を
        キッチンペーパーで包む, キッチンペーパーを敷いたバット) unless it covers (ふきんをかける)."""
        kind = _rules().sheets.get(code.word)
        if code.type not in (CodeType.U, CodeType.T) or kind is None:
            return code
        if kind == "cloth":  # キッチンペーパー: T (it wipes, blots or holds: 包む, 敷いたバット), unless it covers
            as_tool = operation != "cover"
        elif kind == "fabric":  # ふきん: U when it covers, wraps or is laid in (ふきんで包んだふた, ふきんを敷いた鍋);
            # T when it wipes or is the pad a hot pan is set on (ぬれぶきんの上にフライパンを置く)
            as_tool = not (operation in ("cover", "wrap") or operation == "transfer" and code.role == Role.OBJECT)
        elif kind == "mould":  # 型: U (it holds what is poured or baked in it), T as the cutter (で) of a cut
            as_tool = code.role in (Role.TOOL, Role.PLACE) and operation == "cut"
        else:  # ラップ, アルミ箔: U, unless it is the tool (で) of another operation
            as_tool = code.role in (Role.TOOL, Role.PLACE) and operation not in _SHEET_COVERING_OPERATIONS
        wanted = CodeType.T if as_tool else CodeType.U
        if wanted == code.type:
            return code
        role = Role.TOOL if wanted == CodeType.T else Role.TARGET
        return dataclasses.replace(code, type=wanted, id=-1, role=role)

    def _s_allowed(self, code: Code, operation: str) -> bool:
        if code.type != CodeType.S or code.id < 0:
            return True
        found = self._s_ops.get(code.id)
        if found is None:
            self.vocabulary.entry(CodeType.S, code.id)  # an id no S row has: the KeyError it always gave
        excluded, allowed = found
        if not excluded and not allowed:
            return True
        if operation in excluded:
            return False
        return not allowed or operation in allowed

    def flat(self, tasks) -> tuple[Code, ...]:
        """The paper's Fig. 8 order: E and U (text order), C, then each V with its A, F, S, T."""
        places = [c for t in tasks for c in t.codes if c.type in (CodeType.E, CodeType.U)]
        heats = [c for t in tasks for c in t.codes if c.type == CodeType.C]
        flat: list[Code] = sorted(places, key=lambda c: c.start) + heats
        for task in tasks:
            verb = task.verb or Code(CodeType.V, -1, task.operation, "", role=Role.OPERATION)
            flat.append(verb)
            flat.extend(c for c in task.codes if c.type in (CodeType.A, CodeType.F, CodeType.S, CodeType.T))
        return tuple(flat)


_COORDINATING = ("と", "が", "は", "、", "・", "や", "も", ",")
_NOUN_PHRASE_PARTICLES = ("を", "が", "は", "の", "と", "や", "も")  # after a cut style used as a noun (せん切りを)


def _elided_before_topics(items: list[Item], start: int, first_topic: int) -> bool:
    """「…取って半分に、にんにくは…」: a phrase ending in に、 with no food of its own opens the clause
    before the first topic (は) of a parallel construction."""
    for k in range(start + 2, first_topic):
        if items[k].kind is ItemKind.PUNCTUATION and items[k].surface == "、" and \
                items[k - 1].kind is ItemKind.PARTICLE and items[k - 1].surface == "に" and \
                items[k - 2].kind is not ItemKind.CODE and items[k - 2].surface not in _rules().time_nouns and \
                not any(items[j].kind is ItemKind.CODE for j in range(start, k)):  # 煮込む間に、: a time
            return True
    return False


def _coordinated_with_object(items: list[Item], own: list[tuple[int, Code]], marker: str = "を") -> set[int]:
    """Item indices of foods joined by 、/と/や to a later を-marked food of the same clause (酢、しょうゆ、ラー油を);
    with ``marker`` は, to a later topic (薄力粉とベーキングパウダーは)."""
    listed: set[int] = set()
    indices = sorted({i for i, c in own if c.type in FOOD})
    run: list[int] = []
    for i in indices:
        if run and any(items[k].kind not in (ItemKind.PARTICLE, ItemKind.PUNCTUATION) for k in range(run[-1] + 1, i)):
            run = []  # something other than a list mark stands between: a new phrase
        run.append(i)
        if items[i].particle == marker:
            listed.update(run[:-1])
            run = []
        elif items[i].particle not in _COORDINATING and not (
                not items[i].particle and i + 1 < len(items) and items[i + 1].kind is ItemKind.CODE):
            run = []  # (a code with no particle right before another code is one phrase with it)
    return listed


def _qualifies_a_noun(items: list[Item], index: int) -> bool:
    """The code at ``index`` is followed by の and a plain noun (鍋のふち, フライパンの温度): it qualifies that noun."""
    return items[index].particle == "の" and index + 2 < len(items) and items[index + 1].surface == "の" and \
        items[index + 2].kind is ItemKind.WORD and items[index + 2].noun_like


def _manner_keeps_its_object(items: list[Item], index: int, morphemes: tuple, ending: str, end_index: int) -> bool:
    """Whether the verb at ``index`` ends a manner clause 〜ように (a purpose noun of clause_endings.tsv) whose
    を-object stays in it: the verb is a listed operation used as an image of the motion (白身を切るように溶く,
    粉を切るように混ぜる), or a negated transitive verb (卵をくずさないように混ぜる: what not to harm; 肉を重ならない
    ように並べる keeps 肉, 重なる takes no を-object), or the main clause names its own を-object (ご飯を押さえつける
    ように、卵とご飯を混ぜる). An unlisted verb's object with none after it is the main verb's (4をすべらせるように
    のせる); so is a を-object that another argument parts from the clause's verb (豚肉をトングで重ならないように
    並べる: the caller drops only one next to it, adverbs aside)."""
    if ending not in ("purpose", "negative") or end_index >= len(items) or \
            items[end_index].surface not in _rules().purpose_nouns | {"ように"}:
        return False
    item = items[index]
    if item.kind is ItemKind.OPERATION:
        return True
    if ending == "negative":  # a 五段サ行 verb takes a を-object (くずす, 焦がす); 重なる, くっつく take none
        return item.first < len(morphemes) and morphemes[item.first].conj_type.startswith("五段-サ行")
    for k in range(end_index + 1, len(items)):
        if items[k].kind in (ItemKind.OPERATION, ItemKind.VERB):
            return False
        if items[k].kind is ItemKind.CODE and items[k].particle == "を":
            return True
    return False


def _subject_before(items: list[Item], index: int, verb_first: int) -> bool:
    """Whether a が-marked phrase stands between the item at ``index`` and the verb starting at token ``verb_first``
    (塩が in 枝豆を塩がついたまま)."""
    return any(item.first < verb_first and (item.particle == "が" or item.kind is ItemKind.PARTICLE and
                                            item.surface == "が") for item in items[index + 1:])


def _later_object(items: list[Item], index: int, verb_first: int) -> bool:
    """Whether another を-marked phrase stands between the item at ``index`` and the verb starting at token
    ``verb_first`` (間隔を in しゅうまいを間隔をあけて)."""
    for k in range(index + 1, len(items)):
        item = items[k]
        if item.first >= verb_first:
            return False
        if item.kind is ItemKind.PARTICLE and item.surface == "を" and k - 1 != index or item.particle == "を":
            return True  # (the を right after the food is its own)
    return False


def _clause_has_subject(state: _ClauseState, index: int) -> bool:
    """Whether the open clause before ``index`` has a が-marked subject (音が変わり, 火が通ると): a state."""
    items = state.items
    return any(items[k].particle == "が" or items[k].kind is ItemKind.PARTICLE and items[k].surface == "が"
               for k in range(state.clause_start, index))


def _condition_clause_drafts(state: _ClauseState, marker: int) -> None:
    """A condition written before its marker (〜を温め直す場合は, 〜ていたら): the drafts of that clause,
    back to the last comma, are part of the condition."""
    start = max((i for i in range(marker) if state.items[i].kind is ItemKind.PUNCTUATION), default=-1)
    for draft in state.drafts:
        if draft.position > start:
            draft.conditional = True


def _right_before(items: list[Item], code_index: int, verb_index: int) -> bool:
    """The code at ``code_index`` stands right before the verb, or before it and a に or と (ひたひたになる)."""
    between = items[code_index + 1:verb_index]
    return not between or len(between) == 1 and between[0].kind in (ItemKind.PARTICLE, ItemKind.AUXILIARY) and \
        between[0].surface in ("に", "と")


def _first_verb_of_compound(items: list[Item], index: int) -> bool:
    """A compound verb written as two operation items, the first in its 連用形 and nothing between (溶かし入れる,
    ふり入れる, 揉み混ぜる): one task, the first verb's operation (rule 4).  入れる is the second verb of its
    compounds (rule 4's 〜入れる); a 入れ before another verb is a chain with its comma left out (鍋に入れ混ぜながら)."""
    item = items[index]
    return item.kind is ItemKind.OPERATION and index + 1 < len(items) and \
        items[index + 1].kind is ItemKind.OPERATION and item.conj_form.startswith("連用形") and \
        items[index + 1].first == item.last and not all(e.word == "入れる" for e in item.entries)


def _cut_style_before_verb(items: list[Item], index: int) -> bool:
    """4等分に切る, 薄切りに切る: a cut style written as a noun before the verb that cuts; 等分に流し入れる: a
    division as the manner of another operation (pour it into equal parts), no cut of its own."""
    item = items[index]
    if item.kind is ItemKind.OPERATION and item.noun_like and index + 4 < len(items) and \
            items[index + 1].surface == "の" and items[index + 2].kind is ItemKind.WORD and items[index + 2].noun_like \
            and items[index + 3].surface == "に" and items[index + 4].kind is ItemKind.OPERATION:
        # 6等分のくし形に切る: the division qualifies the shape the cut gives (one cut)
        own = {e.attribute("operation") for e in item.entries}
        return bool(own & {e.attribute("operation") for e in items[index + 4].entries})
    if not (item.kind is ItemKind.OPERATION and item.noun_like and index + 2 < len(items) and
            items[index + 1].kind is ItemKind.PARTICLE and items[index + 1].surface in ("に", "の") and
            items[index + 2].kind is ItemKind.OPERATION):
        return False
    own = {e.attribute("operation") for e in item.entries}
    following = {e.attribute("operation") for e in items[index + 2].entries}
    return bool(own & following) or items[index + 1].surface == "に" and "cut" in own and "cut" not in following


_EMOJI_START = 0x1F300


def _remark_after_break(text: str) -> int:
    """Where a decisive remark begins after the last casual break mark (…完成☆混ぜすぎ注意！！), or -1.

    A break mark (vocab/phrases/sentence_breaks.tsv, or an emoji) has text on both sides, no particle or comma
    next to it (☆を加える, 鍋に☆の材料を are group marks) and is not the second of a pair around a label
    (★POINT★).  The sentence is still one (spec 3a rule 1); only its remark is cut off."""
    rules = _rules()
    for k in range(len(text) - 2, 0, -1):
        ch = text[k]
        if not _is_break_mark(ch):
            continue
        before, after = text[k - 1], (text[k + 1:].lstrip(" \u3000") or " ")[0]  # 完成🎉 マヨは…: a space after
        neighbours = rules.group_mark_neighbours  # ☆を加える, 鍋に☆の材料を: a group mark, no break
        if before in neighbours or after in neighbours or after in CLOSING_MARKS or \
                _is_break_mark(after) or ch in text[:k]:
            continue
        return k + 1 if rules.decisive_comment.search(text[k + 1:]) else -1
    return -1


def _is_break_mark(ch: str) -> bool:
    return ch in _rules().break_marks or ord(ch) >= _EMOJI_START


def _explanation_drafts(drafts: list[_Draft], hypothetical_upto: int = 0) -> list[_Draft]:
    """切ると火の通りが早い, 焼きつけることで…: drafts of a hypothetical clause that no operation follows
    explain a consequence; they are no instructions.  ``hypothetical_upto`` counts the drafts before a
    hypothetical clause closed by a verb that is no operation (加熱して酸味をとばすことで…)."""
    last = max((k for k, d in enumerate(drafts) if d.ending == "hypothetical"), default=-1)
    last = max(last, hypothetical_upto - 1)
    if last < 0 or any(not d.commentary for d in drafts[last + 1:]):
        return []
    return drafts[:last + 1]


def _same_food(code: Code, other: Code) -> bool:
    return code.word == other.word or code.surface in other.surface or other.surface in code.surface


def timed_rest(operation: str, codes) -> bool:
    """A rest of a stated length (10分置き, 5分置きます): a temporal clause of cooling after it (粗熱が取れたら,
    冷めたら) waits on its own, a second rest, not a restatement (rule 13); 冷まし、冷めたら is one rest."""
    return operation == "rest" and any(c.type == CodeType.S and c.word[:1].isdigit() for c in codes)


def restates_foods(codes, previous_codes, seen: tuple = ()) -> bool:
    """Whether a relative clause's foods can be those of the operation just instructed (rule 13): each is one of
    its foods (肉を切る。肉を切ったまな板), or, where that operation named none, a food named before (卵を…巻く。
    巻いた卵を): a food named for the first time (ひと口大に切る。半分に切った大葉を) was not its object."""
    foods = [c for c in codes if c.type in FOOD]
    earlier = [c for c in previous_codes if c.type in FOOD] or list(seen)
    return all(any(_same_food(c, o) for o in earlier) for c in foods) and (bool(earlier) or not foods)


def _restates_in_chain(draft: _Draft, previous: _Draft, new_codes: list[Code]) -> bool:
    """Whether ``draft``'s verb restates ``previous``'s operation as the next clause of its て-chain
    (vocab/phrases/chain_restatements.tsv: 弱火にかけ、じっくり加熱する), naming no cookware and no heat level
    that ``previous`` does not: 中火にかけ、フライパンを熱する and 強火で熱し、弱火で温める are two heatings."""
    if draft.entry is None or _rules().chain_restatements.get(draft.entry.word) != previous.operation or \
            draft.operation != previous.operation:
        return False
    heats = {c.word for c in previous.codes if c.type == CodeType.C}
    return not any(c.type in (CodeType.E, CodeType.U) or c.type == CodeType.C and c.word not in heats
                   for c in new_codes)


def _merge_restatements(drafts: list[_Draft]) -> list[_Draft]:
    """Spec 3a rule 2a: 焼き、焼き目がついたら返す and 焼き色が付くまで焼く hold one bake each.

    A temporal clause (〜たら) of the operation just instructed restates it (湯を沸かし、沸騰したら);
    so does an until-clause before the same operation (焼き色が付くまで焼く).  An instruction in a
    temporal clause followed by the same operation is two tasks (混ぜたら味噌を溶く).
    """
    merged: list[_Draft] = []
    for draft in drafts:
        previous = merged[-1] if merged else None
        # 玉ねぎを切り、切った玉ねぎを…: a relative clause of the operation just instructed, on its foods, restates
        # it (rule 13); 肉を焼き、切ったねぎをのせる is a cut of its own.
        if previous is not None and previous.operation == draft.operation and (draft.result_of or draft.relative and
                                                                             restates_foods(draft.codes, previous.codes)):
            continue  # 茹でて、ゆで上がったパスタを…: its head is coded on the main task, the act was just instructed
        new_codes = [c for c in draft.codes if previous is not None and c not in previous.codes]
        adds_nothing = not any(c.type in FOOD or c.type == CodeType.S and c.word[:1].isdigit() for c in new_codes)
        # 湯を沸かし、沸騰したら: a temporal clause of the same operation on nothing new.
        restates = previous is not None and adds_nothing and draft.ending == "temporal" and \
            not timed_rest(previous.operation, previous.codes)
        # ザルにあげて水気を切る: the next clause of a て-chain names the same operation on nothing new.
        restates = restates or (previous is not None and adds_nothing and previous.ending == "connective" and
                                previous.operation in _ONE_ACT_IN_A_CHAIN)
        # 弱火にかけ、じっくり加熱する: a heating verb restating the heating just set (chain_restatements.tsv),
        # with no cookware or other heat level of its own.
        restates = restates or (previous is not None and adds_nothing and previous.ending == "connective" and
                                _restates_in_chain(draft, previous, new_codes))
        if previous is not None and previous.operation == draft.operation and not draft.complemented and \
                not previous.complemented and (previous.ending == "until" or restates):
            previous.codes.extend(c for c in draft.codes if c not in previous.codes)
            previous.own_ending = previous.own_ending or previous.ending
            previous.ending = draft.ending
            continue
        # 干ししいたけは水につけて戻す: a verb that names the result of the operation before it in the chain
        # (vocab/phrases/result_verbs.tsv) is that one act.
        if previous is not None and adds_nothing and previous.ending == "connective" and draft.entry is not None and \
                not previous.complemented and _rules().result_verbs.get(draft.entry.word) == previous.operation:
            previous.codes.extend(c for c in draft.codes if c not in previous.codes)
            previous.own_ending = previous.own_ending or previous.ending
            previous.ending = draft.ending
            continue
        # 生地を8等分して丸める: dividing a mass into portions, with the shaping as the next operation of its
        # て-chain, is part of that act (vocab/phrases/portion_verbs.tsv): one task, the later one's, on both
        # clauses' codes.  Another operation between (4等分し、手に油を塗って…整える) leaves the division a task.
        if previous is not None and previous.ending == "connective" and previous.entry is not None and \
                not previous.complemented and not draft.complemented and \
                _rules().portion_verbs.get(previous.entry.word.removesuffix("する")) == draft.operation:
            draft.codes[:0] = [c for c in previous.codes if c not in draft.codes]
            merged[-1] = draft
            continue
        merged.append(draft)
    return merged


@functools.lru_cache(maxsize=1024)
def _in_any_script(argument: str) -> frozenset[str]:
    """The words of a row condition (ヘタ|芯|種) with their hiragana spellings (へた, しん, たね): a recipe written in
    hiragana names the same object (spec section 1: script variants are one word)."""
    words = set(argument.split("|"))
    for word in tuple(words):
        spelled = kana_spelling(word) or katakana_to_hiragana(word)
        if len(spelled) >= 2:
            words.add(spelled)
    return frozenset(words)


def _ending(items: list[Item], index: int) -> tuple[str, int]:
    """How the verb at ``index`` ends its clause, and the index of the first item after its endings.

    negative (入れずに), purpose (塗るように), time (焼くときに, 煮立つ前に), comment (かけても美味しい),
    relative (切った玉ねぎ), connective (入れ、/入れて/入れたら/混ぜながら), final (the end).
    """
    j = index + 1
    negative = False
    chain = []
    while j < len(items):
        item = items[j]
        if item.kind is ItemKind.AUXILIARY or (item.kind is ItemKind.PARTICLE and item.surface in ("て", "で") and not chain[-1:] == ["、"]):
            chain.append(item.surface)
            if item.kind is ItemKind.AUXILIARY and any(item.surface.startswith(k) for k in ("な", "ず", "ぬ", "ん")) and \
                    item.surface not in ("ながら",):
                negative = True
            j += 1
            continue
        if item.kind is ItemKind.VERB and chain and chain[-1] in ("て", "で") and _is_aux_verb(item):
            chain.append(item.surface)
            j += 1
            continue
        break
    nxt = items[j] if j < len(items) else None
    if negative:
        return "negative", j
    if nxt is not None and not chain and nxt.kind in (ItemKind.WORD, ItemKind.AUXILIARY) and \
            nxt.surface.startswith(_rules().modifier_prefixes):
        reasons = _rules().reason_particles
        after = [item.surface for item in items[j + 1:j + 3]]
        if after[:1] and after[0] in reasons or len(after) == 2 and after[0] + after[1] in reasons:
            return "reason", j + 2 + (after[0] not in reasons)  # 脂が出やすいので: a reason, no noun described
        return "modifier", j
    if any(c in ("たら", "だら") for c in chain):
        return "temporal", j
    if "ば" in chain:
        return "hypothetical", j  # 包めば…持ちます: an instruction only if one follows
    if nxt is None:
        if chain and chain[-1] in ("いる", "います", "いた", "ている") or "い" in chain and "て" in chain and \
                chain[-1] in ("る", "ます"):
            return "comment", j
        return "final", j
    if nxt.kind is ItemKind.PARTICLE and nxt.surface in ("ても", "でも") or \
            (nxt.kind is ItemKind.PARTICLE and nxt.surface in ("も",) and chain[-1:] in (["て"], ["で"])):
        return ("comment", j) if _evaluation_follows(items, j + 1) else ("hypothetical", j + 1)  # 煮込んでも
    if nxt.kind is ItemKind.PARTICLE and nxt.surface == "ば" and \
            _rules().sufficient.search("".join(item.surface for item in items[j:])):
        return "hypothetical", j + 1  # 煮ればOK, 振ればよい: the instruction, said to be enough
    if nxt.kind is ItemKind.PARTICLE and nxt.surface in ("と", "ば") and _evaluation_follows(items, j + 1):
        return "comment", j
    if nxt.kind is ItemKind.PARTICLE and nxt.surface == "と" and not chain[-1:] in (["て"], ["で"], ["た"], ["だ"]):
        return "hypothetical", j + 1  # 小さめに切ると火の通りが早い: an instruction only if one follows
    if nxt.surface == "こと" and not chain and (j + 1 == len(items) or items[j + 1].kind is ItemKind.PUNCTUATION and
                                               items[j + 1].surface in ("。", "！", "!")):
        return "final", j + 1  # 洗剤で洗うこと。: a handout's instruction, the sentence's last verb (webstyle9 NOTES)
    if nxt.surface == "こと" and j + 1 < len(items) and items[j + 1].surface in ("で", "により", "によって"):
        return "hypothetical", j + 2  # 焼きつけることで…生まれます
    if nxt.kind in (ItemKind.WORD, ItemKind.AUXILIARY) and nxt.surface in _rules().comment_words:
        return "comment", j
    if j + 1 < len(items) and nxt.surface + items[j + 1].surface in _rules().nominal_endings:
        return "nominal", j  # 焼くのがコツ, 取り出すのは…ためです: the clause is what a remark is about
    if nxt.surface in _rules().degree_words and j + 1 < len(items) and items[j + 1].surface == "の":
        return "modifier", j  # 大根とかぶるくらいの水を入れる: the clause measures a noun; 大根と stays
    if nxt.surface in _rules().degree_words and j + 1 < len(items) and items[j + 1].surface == "まで":
        return "until", j + 2  # 生地を型からあふれるくらいまで流す: how far the next verb goes, as 〜まで
    if nxt.kind is ItemKind.PARTICLE and nxt.surface in _rules().proportion_words:
        return "hypothetical", j + 1  # 細かく刻むほど香りが移る: an instruction only if one follows
    if items[index].kind is ItemKind.VERB and chain[-1:] not in (["て"], ["で"]) and nxt.kind is ItemKind.PARTICLE:
        reasons = _rules().reason_particles  # (豆乳が)分離するから, 固まるので (の + で): a consequence as a reason
        if nxt.surface in reasons:
            return "reason", j + 1
        if j + 1 < len(items) and nxt.surface + items[j + 1].surface in reasons:
            return "reason", j + 2
    if nxt.kind is ItemKind.WORD and chain[-1:] in (["た"], ["だ"]) and nxt.surface in _rules().kept_nouns:
        return "kept", j  # ラップをしたまま置く, 火から下ろした状態で混ぜる: a state kept, not an act now
    if nxt.kind in (ItemKind.WORD, ItemKind.CODE) and (nxt.surface in _rules().time_nouns) and not (chain and chain[-1] in ("て",)):
        return "time", j
    if nxt.kind is ItemKind.PARTICLE and nxt.surface in ("まで",):
        return "until", j + 1
    if nxt.kind is ItemKind.PARTICLE and nxt.surface in ("ば",):
        return "hypothetical", j + 1
    if nxt.kind is ItemKind.PARTICLE and nxt.surface in ("までに",):
        return "time", j
    if nxt.kind is ItemKind.WORD and nxt.surface in _rules().purpose_nouns:
        return "purpose", j
    if nxt.kind is ItemKind.PARTICLE and nxt.surface in ("ように", "ために"):
        return "purpose", j
    # 切った玉ねぎ, 空いているところ (the progressive ている before a noun is attributive too)
    ends_attributive = chain[-1:] in (["た"], ["だ"]) or chain[-2:] in (["て", "いる"], ["で", "いる"]) or \
        (not chain and items[index].conj_form.startswith("連体形"))
    if nxt.noun_like and ends_attributive and (not chain or chain[-1] not in ("て", "で")) and \
            items[index].kind in (ItemKind.OPERATION, ItemKind.VERB) and not _noun_verb(items[index]):
        return "relative", j
    return "connective", j


def _noun_verb(item: Item) -> bool:
    """Cut styles and similar operations written as nouns (半月切り) do not start relative clauses."""
    return item.noun_like


def _is_aux_verb(item: Item) -> bool:
    return item.surface in _rules().auxiliary_verbs


def _evaluation_follows(items: list[Item], j: int) -> bool:
    for item in items[j:j + 3]:
        if item.surface.startswith(_rules().evaluations):
            return True
    return False


#: What :func:`_conditional_marker` looks at besides the conditionals table's first characters: an item of
#: these kinds is never a marker, and a word is one only when it is, or ends with, one of these.
_NEVER_MARKERS = (ItemKind.CODE, ItemKind.OPERATION, ItemKind.PUNCTUATION)
_OTHER_MARKERS = frozenset(p.removesuffix("ば") for p in default_phrases()["condition_words"].patterns("word"))
_MARKER_ENDINGS = tuple(form for p in default_phrases()["condition_words"].patterns("ending")
                        for form in (p, p.removesuffix("ば")))


def _conditional_marker(items: list[Item], index: int, text: str) -> str:
    """"sentence" for a condition that governs the rest of the sentence (もし…ければ, 〜場合),
    "clause" for an option that covers its own clause (お好みで, あれば), "framing" for a ば-condition set
    off by a comma (セロリがあれば、…: the rest of the sentence, its subject kept), "" for none.

    Sequencer.sequence asks this only of items that pass its pre-filter (kind, the table's first characters,
    _OTHER_MARKERS, _MARKER_ENDINGS): a word tested below besides the table goes into those too
    (tests/test_speed_equivalence.py checks the filter against this function)."""
    item = items[index]
    if item.kind in (ItemKind.CODE, ItemKind.OPERATION, ItemKind.PUNCTUATION):
        return ""
    row = None
    rules = _rules()
    if not item.surface or item.surface[0] in rules.conditional_starts:
        rest = item.surface + "".join(i.surface for i in items[index + 1:index + 4])
        row = rules.conditionals.longest_prefix(rest)
        if row is not None and not _ends_on_an_item(items, index, len(row.pattern)):
            row = None  # 玉ねぎ|も|しっかり: も and the start of しっかり spell no もし
    if row is not None:
        if row.meaning == "framing":  # セロリがあれば、筋を取って切る: with a comma, the rest of the sentence
            return "framing" if _comma_after(items, index, len(row.pattern)) else "clause"
        return "" if row.meaning == "none" else row.meaning
    if item.surface in ("あれ", "なけれ") and index + 1 < len(items) and items[index + 1].surface == "ば":
        return "framing" if _comma_after(items, index, len(item.surface) + 1) else "clause"
    if item.surface.endswith("ければ") or (item.surface.endswith("けれ") and index + 1 < len(items) and
                                          items[index + 1].surface == "ば"):
        # 大きければ一口大に切り、…: the clause it heads (もし makes it the sentence's); 固ければ、…: the rest
        width = len(item.surface) + (0 if item.surface.endswith("ば") else 1)
        return "framing" if _comma_after(items, index, width) else "clause"
    if item.surface == "場合":
        return "sentence"
    if item.surface == "なら" and index > 0 and item.kind is not ItemKind.VERB:  # 固くならないように: the verb なる
        return "sentence"
    return ""


def _ends_on_an_item(items: list[Item], index: int, width: int) -> bool:
    """Whether the items from ``index`` on end exactly ``width`` characters on (a conditionals.tsv pattern is whole
    words: お|好み|で is お好みで, but も|しっかり holds no もし)."""
    length = 0
    for item in items[index:]:
        length += len(item.surface)
        if length >= width:
            return length == width
    return False


def _names_part_with_its_food(surface: str, words: set[str]) -> bool:
    """キャベツの芯 (a vocabulary form of キャベツ): the part after 〜の is one of ``words`` (芯を取る is trim)."""
    head, particle, part = surface.rpartition("の")
    return bool(head) and bool(particle) and part in words


def _marked_object(items: list[Item], index: int) -> bool:
    """The food at ``index`` is marked を, directly or through a part or portion of it (牛乳の2/3量を, 卵の半量を)."""
    if items[index].particle == "を":
        return True
    if items[index].particle != "の":
        return False
    for k in range(index + 2, min(index + 7, len(items))):
        if items[k].kind is ItemKind.PARTICLE:
            return items[k].surface == "を" and k > index + 2
        if items[k].kind not in (ItemKind.WORD, ItemKind.PUNCTUATION) or items[k].surface in ("、", "。"):
            return False
    return False


def _comma_after(items: list[Item], index: int, width: int) -> bool:
    """Whether the ``width`` characters of item text from ``index`` (a marker such as あれば) are followed
    by 、: a ば-condition set off by a comma governs the rest of the sentence."""
    covered = 0
    for k in range(index, len(items)):
        if covered >= width:
            return items[k].kind is ItemKind.PUNCTUATION and items[k].surface in ("、", ",")
        covered += len(items[k].surface)
    return False


def _makes_a_state(morphemes, first: int) -> bool:
    """シャキッとさせる, しんなりする: an adverb (with と) before する/させる names the state to reach; the adverb
    is the clause's predicate, not a manner of the next operation (spec 3a rule 11)."""
    if first >= len(morphemes) or morphemes[first].key != "為る" or first == 0:
        return False
    before = morphemes[first - 1]
    if before.surface == "と" and before.pos1 == "助詞" and first >= 2:
        before = morphemes[first - 2]
    return before.pos1 == "副詞"


def _sentence_is_commentary(state: _ClauseState) -> bool:
    """:func:`_commentary_predicate` of the sentence being sequenced, found once (it reads the text only)."""
    if state.commentary is None:
        state.commentary = _commentary_predicate(state.items, state.text)
    return state.commentary


def _commentary_predicate(items: list[Item], text: str) -> bool:
    rules = _rules()
    return bool(rules.comment_endings.search(text) or rules.comment_anywhere.search(text))


@dataclass(frozen=True)
class ExclusionDecision:
    reason: Exclusion | None
    note: str


_NOTE_MARKS = ("※", "★", "☆", "*", "＊")  # a note line (spec 3a rule 8)
# ※ then a word (not a particle: ※の材料を加える is a group mark): a note line; its instructions are advice
# (spec 3a rule 8).
_NOTE_LINE = re.compile(r"^\s*※\s*(?![のをにへでとはもがや、,])\S")
_QUOTE_OPEN, _QUOTE_CLOSE = "「『", "」』"
_SPEAKER_MAX_CHARS = 15  # 「…」と料理家の先生。: what may follow a quote that is the whole sentence


def _is_quoted_remark(text: str) -> bool:
    """The sentence is a quotation (「…」, 「…」と先生): the cook's commentary, not an instruction."""
    if not text.startswith(tuple(_QUOTE_OPEN)):
        return False
    close = max(text.rfind(c) for c in _QUOTE_CLOSE)
    if close < 0:
        return True  # a quote that runs on over the next sentences
    tail = text[close + 1:].strip(CLOSING_MARKS + "、,")
    return len(tail) <= _SPEAKER_MAX_CHARS and (not tail or tail.startswith(("と", "って", "by", "(")))


_URL = re.compile(r"https?://\S+|www\.\S+")


def decide_exclusion(sentence: str, result: SentenceTasks) -> ExclusionDecision:
    """Why the robot cannot act on a sentence, or ``None`` to keep it (spec section 2)."""
    text = sentence.strip()
    without_url = _URL.sub("", text).strip(" :：<>()（）[]「」、。")
    if not without_url and _URL.search(text):
        return ExclusionDecision(Exclusion.COMMENT, "a link only")
    from kitchen_planner.analysis.textnorm import has_japanese
    if not has_japanese(text):
        return ExclusionDecision(Exclusion.NO_COOKING, "no Japanese text")
    if _rules().reference.search(text):
        return ExclusionDecision(Exclusion.REFERENCE, "refers to another recipe or page")
    if _rules().tips.search(text):
        return ExclusionDecision(Exclusion.COMMENT, "a tips line (POINT, コツ)")
    if (text.startswith(_NOTE_MARKS) or _NOTE_LINE.match(text)) and result.conditional and result.tasks and \
            not result.commentary:
        # ＊豚肉で作る場合は…炒めてください: a note's alternative under a condition (rule 8)
        return ExclusionDecision(Exclusion.CONDITIONAL, "a note whose only actions are conditional")
    if text.startswith(_NOTE_MARKS) and (result.commentary or result.conditional or not result.tasks):
        return ExclusionDecision(Exclusion.COMMENT, "advice in a note")
    if _NOTE_LINE.match(text):  # ※途中で煮汁が少なくなったら、だし汁を足してください: a note, not a step
        return ExclusionDecision(Exclusion.COMMENT, "advice worded as an instruction in a ※ note")
    if _is_quoted_remark(text):
        return ExclusionDecision(Exclusion.COMMENT, "the cook's words in quotes")
    rules = _rules()
    names_completion = bool(rules.not_procedure_start.search(text) or rules.not_procedure_end.search(text) or
                            rules.make_dish.search(text))
    completion = rules.not_procedure_end.search(text)
    if result.tasks and names_completion and all(t.complemented or (completion is not None and t.verb is not None and
                                                  t.verb.start >= completion.start()) for t in result.tasks):
        return ExclusionDecision(Exclusion.NOT_PROCEDURE, "names the dish or its completion, no action")
    if not result.tasks and result.commentary and result.had_verbs and _rules().decisive_comment.search(text):
        return ExclusionDecision(Exclusion.COMMENT, "a remark, advice or the author's experience, no action")
    if result.tasks:
        if result.conditional:
            return ExclusionDecision(Exclusion.CONDITIONAL, "its only actions are optional or conditional")
        if text.lstrip().startswith(_NOTE_MARKS) and result.commentary:
            return ExclusionDecision(Exclusion.COMMENT, "advice in a note")
        return ExclusionDecision(None, "")
    if names_completion:
        return ExclusionDecision(Exclusion.NOT_PROCEDURE, "names the dish or its completion, no action")
    if result.commentary and not result.had_verbs:
        return ExclusionDecision(Exclusion.COMMENT, "a remark with no action, optional or not (お好みでどうぞ)")
    if result.conditional:
        return ExclusionDecision(Exclusion.CONDITIONAL, "its only actions are optional or conditional")
    if result.commentary or not result.had_verbs or text.startswith(_NOTE_MARKS):
        return ExclusionDecision(Exclusion.COMMENT, "a remark, advice or the author's experience, no action")
    return ExclusionDecision(Exclusion.NO_COOKING, "no cooking operation the robot can carry out")
