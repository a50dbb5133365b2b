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
before an A or F.  A sentence with codes but no operation gets the
complement V' the vocabulary names for its code types (「◎の調味料を。」 -> add).
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from kitchen_planner.types import Item, ItemKind, SentenceCodes, Code, CodeType, Exclusion, Role, Task, VocabEntry
from kitchen_planner.analysis.vocabulary import Vocabulary

FOOD = (CodeType.A, CodeType.F)
_CARRIED = (CodeType.E, CodeType.U, CodeType.T, CodeType.C)
_ADVERB_KINDS = ("manner", "degree")
_REMOVED_BY = {"drain": ("汁", "油", "水気", "汁気", "水分", "水", "湯", "余分な油", "油分"),
               "wipe": ("油", "水気", "汁気", "水分", "水", "汚れ"),
               "skim": ("アク", "灰汁", "あく"),
               # what trimming removes is a part, not a food of the task (余分な脂を取り除く)
               "trim": ("脂", "油", "余分な脂", "筋", "スジ", "すじ", "種", "タネ", "ワタ", "わた", "背ワタ", "背わた",
                        "ヘタ", "へた", "芯", "根", "ひげ根", "石づき", "皮", "軸")}
_TIME_NOUNS = ("時", "とき", "前", "まえ", "際", "うち", "内", "間", "まで")
_PURPOSE_NOUNS = ("様", "よう", "為", "ため")
_EVALUATIONS = ("◎", "○", "◯", "美味しい", "おいしい", "旨い", "うまい", "良い", "よい", "いい", "綺麗", "きれい", "楽", "便利", "可", "OK",
                "ok", "大丈夫", "構う", "お勧め", "おすすめ", "オススメ", "簡単", "ベスト", "good")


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
    verb_start: int = -1  # character offset of the verb in the sentence
    topics: tuple = ()  # (code start, item index) of foods marked with は (鶏肉は…、玉ねぎは…)


@dataclass(frozen=True)
class SentenceTasks:
    tasks: tuple[Task, ...]
    conditional: bool  # every task lies under a conditional (お好みで, もし...)
    commentary: bool  # the sentence's predicate is commentary (〜ても美味しい, 〜らしい)
    had_verbs: bool  # any verb at all (an operation or another)
    flat: tuple[Code, ...]
    codes_found: bool


class Sequencer:
    def __init__(self, vocabulary: Vocabulary):
        self.vocabulary = vocabulary
        self._complements: dict[CodeType, VocabEntry] = {}
        for entry in vocabulary.entries(CodeType.V):
            for kind in filter(None, entry.attribute("complements").split(",")):
                self._complements.setdefault(CodeType(kind.strip()), entry)

    # ------------------------------------------------------------------

    def sequence(self, sentence: SentenceCodes) -> SentenceTasks:
        items = list(sentence.items)
        drafts: list[_Draft] = []
        pending: list[tuple[int, Code]] = []  # (item index, code)
        carried: list[Code] = []
        clause_start = 0
        relative_anchor = -1  # item index of the last relative clause's head
        conditional = False
        conditional_seen = False
        had_verbs = False
        text = sentence.text
        skip_until = -1
        for index, item in enumerate(items):
            if index < skip_until:
                continue
            scope = _conditional_marker(items, index, text)
            if scope:
                conditional = scope
                conditional_seen = True
            if item.kind is ItemKind.CODE:
                heated = item.codes[0].type == CodeType.C and item.codes[0].word == "heated"
                if heated and any(c.type in FOOD and c.role == Role.OBJECT for _, c in pending) and \
                        index + 1 < len(items) and items[index + 1].kind is ItemKind.CODE:
                    # 油を熱したフライパン: a heat task of its own before the pan is used (rule 5).
                    head = items[index + 1]
                    own = [c for i, c in pending if i > relative_anchor]
                    entry = self._heat_entry()
                    drafts.append(_Draft(entry, "heat", own + list(head.codes), item, conditional=conditional,
                                         position=index))
                    pending = [(i, c) for i, c in pending if i <= relative_anchor]
                    relative_anchor = index + 1
                    continue
                pending.extend((index, code) for code in item.codes)
                continue
            if item.kind not in (ItemKind.OPERATION, ItemKind.VERB):
                continue
            had_verbs = True
            verb_index = index
            if item.kind is ItemKind.OPERATION and index + 1 < len(items) and items[index + 1].kind is ItemKind.OPERATION and \
                    item.conj_form.startswith("連用形") and \
                    all(e.word == "入れる" for e in items[index + 1].entries):
                verb_index = index + 1  # 溶かし入れる, ふり入れる: the first verb is the operation (rule 4)
                skip_until = index + 2
            if item.kind is ItemKind.OPERATION and item.noun_like and index + 2 < len(items) and \
                    items[index + 1].kind is ItemKind.PARTICLE and items[index + 1].surface == "に" and \
                    items[index + 2].kind is ItemKind.OPERATION:
                continue  # 4等分に切る, 薄切りに切る: the noun names how the next verb cuts
            ending, end_index = _ending(items, verb_index)
            if ending == "modifier":
                continue  # 食べやすい大きさ: the verb only describes a noun
            entry = None
            if item.kind is ItemKind.OPERATION and ending not in ("negative", "purpose", "time", "comment"):
                entry = self._resolve(item, items, clause_start, index, pending, carried)
            if ending == "relative":
                head = items[end_index] if end_index < len(items) else None
                own = [(i, c) for i, c in pending if i > relative_anchor]
                if entry is not None:
                    depends = set(filter(None, entry.attribute("depends").split(",")))
                    takes_target = bool(depends & {"E", "U"})
                    # A relative clause holds its own object, tool and destination, not a food coordinated
                    # with its head (コーンと[水気を切った]ツナ) nor a destination it cannot take
                    # ([豆腐の上に] 刻んだねぎ).
                    taken = [(i, c) for i, c in own
                             if (c.type.value in depends or c.type == CodeType.S)
                             and items[i].particle not in _COORDINATING
                             and not (c.role == Role.TARGET and c.type in FOOD and not takes_target)]
                    codes = [c for _, c in taken] + list(item.codes) + \
                        (list(head.codes) if head is not None and head.kind is ItemKind.CODE else [])
                    drafts.append(_Draft(entry, entry.attribute("operation"), codes, item,
                                         conditional=bool(conditional), position=index))
                    pending = [(i, c) for i, c in pending if (i, c) not in taken]
                else:
                    # A state or other verb modifying a noun (焼き色のついた肉): its subject is not coded.
                    subject = [(i, c) for i, c in own if items[i].particle in ("が", "の")]
                    carried.extend(c for _, c in subject if c.type in _CARRIED)
                    pending = [(i, c) for i, c in pending if (i, c) not in subject]
                relative_anchor = end_index
                continue
            if entry is not None:
                codes = carried + [c for _, c in pending] + list(item.codes)
                topics = tuple((c.start, i) for i, c in pending if items[i].particle == "は" and c.type in FOOD)
                drafts.append(_Draft(entry, entry.attribute("operation"), codes, item, conditional=bool(conditional),
                                     commentary=ending == "comment", position=index, ending=ending,
                                     topics=topics))
                carried = []
                if conditional == "clause":
                    conditional = False  # お好みで, あれば: the option covers its own clause only
            else:
                # Not an operation, or a state clause: foods are not coded; the rest moves on (rules 2b, 5).
                carried.extend(c for _, c in pending if c.type in _CARRIED or
                               (c.type == CodeType.S and not self._is_adverb(c)))
            pending = []
            clause_start = end_index
            relative_anchor = -1
            if ending == "comment":
                # 〜かけても美味しい: the verb before the evaluation is no action.
                if entry is not None:
                    drafts[-1].commentary = True
        trailing = [c for _, c in pending]
        if trailing:
            foods = [c for c in trailing if c.type in FOOD]
            rest = [c for c in trailing if c.type not in FOOD]
            predicate = had_verbs or any(sentence.morphemes[i.first].pos1 == "形容詞" for i in items
                                         if i.kind is ItemKind.WORD) or _commentary_predicate(items, text)
            if drafts and not foods:
                drafts[-1].codes.extend(carried + rest)
            elif not predicate and (foods or (not drafts and trailing)):
                complement = self._complement(trailing)
                if complement is not None:
                    drafts.append(_Draft(complement, complement.attribute("operation"), carried + trailing, None,
                                         complemented=True, conditional=conditional, position=len(items)))
        if _DECISIVE_COMMENT.search(text):
            drafts = []  # the sentence's predicate makes all of it a remark (〜と綺麗, 〜に注意, 〜ている)
        for draft in drafts:
            if draft.verb_item is not None and draft.verb_item.first < len(sentence.morphemes):
                draft.verb_start = sentence.morphemes[draft.verb_item.first].start
        drafts = [d for d in drafts if not d.commentary]
        drafts = _merge_restatements(drafts)
        tasks = []
        for draft in drafts:
            tasks.extend(self._finish(draft))
        all_conditional = bool(drafts) and all(d.conditional for d in drafts)
        commentary = _commentary_predicate(items, text) or bool(_DECISIVE_COMMENT.search(text))
        flat = self._flat(tasks)
        return SentenceTasks(tasks=tuple(tasks), conditional=all_conditional or (not drafts and conditional_seen),
                             commentary=commentary, had_verbs=had_verbs, flat=flat,
                             codes_found=bool(sentence.matches))

    # ------------------------------------------------------------------

    def _heat_entry(self) -> VocabEntry:
        for entry in self.vocabulary.entries(CodeType.V):
            if entry.attribute("operation") == "heat":
                return entry
        raise LookupError("the V table has no heat operation")

    def _is_adverb(self, code: Code) -> bool:
        if code.type != CodeType.S or code.id < 0:
            return False
        return self.vocabulary.entry(CodeType.S, code.id).attribute("kind") in _ADVERB_KINDS

    def _complement(self, codes: list[Code]) -> VocabEntry | None:
        for kind in (CodeType.A, CodeType.F, CodeType.T, CodeType.S, CodeType.E, CodeType.U, CodeType.C):
            if any(c.type == kind for c in codes) and kind in self._complements:
                return self._complements[kind]
        return None

    def _resolve(self, item: Item, items: list[Item], clause_start: int, index: int,
                 pending: list[tuple[int, Code]], carried: list[Code]) -> VocabEntry | None:
        """Pick the V row whose `when` conditions hold in this clause (rows with conditions first)."""
        clause = items[clause_start:index]
        codes = carried + [c for _, c in pending]
        conditional_rows = [e for e in item.entries if e.attribute("when")]
        plain_rows = [e for e in item.entries if not e.attribute("when")]
        for entry in conditional_rows:
            if all(self._holds(p.strip(), clause, codes, items, index) for p in entry.attribute("when").split(",")):
                return entry
        return plain_rows[0] if plain_rows else None

    def _holds(self, predicate: str, clause: list[Item], codes: list[Code], items: list[Item], index: int) -> bool:
        name, _, argument = predicate.partition(":")
        if name == "target":
            return any(i.particle in ("に", "へ") for i in clause if i.kind is ItemKind.CODE) or \
                any(i.kind is ItemKind.PARTICLE and i.surface in ("に", "へ") and k > 0 and clause[k - 1].noun_like
                    for k, i in enumerate(clause))
        if name == "duration":
            return any(c.type == CodeType.S and re.search(r"(分|秒|時間|晩|日|昼夜)$", c.word) for c in codes)
        if name == "object":
            words = set(argument.split("|"))
            for k, i in enumerate(clause):
                nxt = clause[k + 1] if k + 1 < len(clause) else None
                marked = i.particle == "を" or (nxt is not None and nxt.surface == "を")
                if marked and (i.surface in words or any(c.word in words for c in i.codes)):
                    return True
            return False
        if name == "object-type":
            kinds = {CodeType(k) for k in argument.split("|")}
            return any(c.type in kinds and c.role == Role.OBJECT for c in codes)
        if name == "with":
            words = set(argument.split("|"))
            return any(c.word in words for c in codes)
        if name == "after":
            previous = items[index - 1] if index > 0 else None
            return previous is not None and previous.kind is ItemKind.CODE and \
                previous.codes[0].type.value == argument
        return False

    def _finish(self, draft: _Draft) -> list[Task]:
        operation = draft.operation
        codes = sorted(draft.codes, key=lambda c: c.start)
        # Rule 6: what drain, wipe and skim remove is not coded.
        removed = _REMOVED_BY.get(operation, ())
        codes = [c for c in codes if not (c.type in FOOD and (c.word in removed or c.surface in removed))]
        # S codes limited to some operations (vocab S `ops`).
        codes = [c for c in codes if self._s_allowed(c, operation)]
        # The paper's sorting rule 1: an adverb S written before an A or F (of the clause, before its verb)
        # is removed: 適当に紹興酒も入れる.
        verb_start = draft.verb_start if draft.verb_start >= 0 else 1 << 30
        food_starts = [c.start for c in codes if c.type in FOOD and c.start < verb_start]
        codes = [c for c in codes if not (self._is_adverb(c) and any(start > c.start for start in food_starts))]
        # heat_off names its heat change itself; so does a preheat verb.
        if operation in ("heat_off",):
            codes = [c for c in codes if not (c.type == CodeType.C and c.word == "off")]
        verb = None
        if draft.verb_item is not None and draft.entry is not None:
            verb = Code(CodeType.V, draft.entry.id, draft.entry.word, draft.verb_item.surface,
                        role=Role.OPERATION, start=max(draft.verb_start, 0))
        # Rule 4: a parallel construction with an elided verb gives one task per food (鶏肉は…、玉ねぎは…).
        phrases: dict[int, list[Code]] = {}  # item index -> its foods (a group mark is one phrase)
        starts = dict(draft.topics)
        for code in codes:
            if code.start in starts:
                phrases.setdefault(starts[code.start], []).append(code)
        if len(phrases) >= 2:
            topical = [c for foods in phrases.values() for c in foods]
            others = [c for c in codes if c not in topical]
            return [Task(operation, tuple(sorted(foods + others, key=lambda c: c.start)), draft.complemented, verb)
                    for foods in phrases.values()]
        return [Task(operation, tuple(codes), draft.complemented, verb)]

    def _s_allowed(self, code: Code, operation: str) -> bool:
        if code.type != CodeType.S or code.id < 0:
            return True
        ops = [o.strip() for o in self.vocabulary.entry(CodeType.S, code.id).attribute("ops").split(",") if o.strip()]
        if not ops:
            return True
        excluded = {o[1:] for o in ops if o.startswith("!")}
        allowed = {o for o in ops if not o.startswith("!")}
        if operation in excluded:
            return False
        return not allowed or operation in allowed

    def _flat(self, tasks: list[Task]) -> tuple[Code, ...]:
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


def _merge_restatements(drafts: list[_Draft]) -> list[_Draft]:
    """Spec 3a rule 2a: 焼き、焼き目がついたら返す and 焼き色が付くまで焼く hold one bake each.

    A temporal clause (〜たら) of the operation just instructed restates it (湯を沸かし、沸騰したら);
    so does an until-clause before the same operation (焼き色が付くまで焼く).  An instruction in a
    temporal clause followed by the same operation is two tasks (混ぜたら味噌を溶く).
    """
    merged: list[_Draft] = []
    for draft in drafts:
        previous = merged[-1] if merged else None
        restates = draft.ending == "temporal" and not any(c.type in FOOD for c in draft.codes if c not in
                                                           previous.codes) if previous is not None else False
        if previous is not None and previous.operation == draft.operation and not draft.complemented and \
                not previous.complemented and (previous.ending == "until" or restates):
            previous.codes.extend(c for c in draft.codes if c not in previous.codes)
            previous.ending = draft.ending
            continue
        merged.append(draft)
    return merged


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
            nxt.surface.startswith(("やす", "にく", "づら", "がち")):
        return "modifier", j
    if any(c in ("たら", "ば", "だら") for c in chain):
        return "temporal", j
    if nxt is None:
        if chain and chain[-1] in ("いる", "います", "いた", "ている") or "い" in chain and "て" in chain and \
                chain[-1] in ("る", "ます"):
            return "comment", j
        return "final", j
    if nxt.kind is ItemKind.PARTICLE and nxt.surface in ("ても", "でも") or \
            (nxt.kind is ItemKind.PARTICLE and nxt.surface in ("も",) and chain[-1:] in (["て"], ["で"])):
        return ("comment", j) if _evaluation_follows(items, j + 1) else ("connective", j + 1)
    if nxt.kind is ItemKind.PARTICLE and nxt.surface in ("と", "ば") and _evaluation_follows(items, j + 1):
        return "comment", j
    if nxt.kind is ItemKind.WORD and nxt.surface in ("らしい", "そう"):
        return "comment", j
    if nxt.kind is ItemKind.AUXILIARY and nxt.surface in ("らしい",):
        return "comment", j
    if nxt.kind in (ItemKind.WORD, ItemKind.CODE) and (nxt.surface in _TIME_NOUNS) and not (chain and chain[-1] in ("て",)):
        return "time", j
    if nxt.kind is ItemKind.PARTICLE and nxt.surface in ("まで",):
        return "until", j + 1
    if nxt.kind is ItemKind.PARTICLE and nxt.surface in ("ば",):
        return "temporal", j + 1
    if nxt.kind is ItemKind.PARTICLE and nxt.surface in ("までに",):
        return "time", j
    if nxt.kind is ItemKind.WORD and nxt.surface in _PURPOSE_NOUNS:
        return "purpose", j
    if nxt.kind is ItemKind.PARTICLE and nxt.surface in ("ように", "ために"):
        return "purpose", j
    ends_attributive = chain[-1:] in (["た"], ["だ"]) or (not chain and items[index].conj_form.startswith("連体形"))
    if nxt.noun_like and ends_attributive and (not chain or chain[-1] not in ("て", "で")) and \
            items[index].kind in (ItemKind.OPERATION, ItemKind.VERB) and not _noun_verb(items[index]):
        return "relative", j
    return "connective", j


def _noun_verb(item: Item) -> bool:
    """Cut styles and similar operations written as nouns (半月切り) do not start relative clauses."""
    return item.noun_like


def _is_aux_verb(item: Item) -> bool:
    return item.surface in ("おく", "おい", "おき", "いる", "い", "おいた", "くる", "き", "しまう", "しまっ", "みる", "み",
                            "ある", "あっ", "いく", "いっ", "ください", "下さい")


def _evaluation_follows(items: list[Item], j: int) -> bool:
    for item in items[j:j + 3]:
        if any(item.surface.startswith(e) for e in _EVALUATIONS):
            return True
    return False


_CONDITIONAL_PATTERNS = re.compile(
    r"^(もし(?!くは)|お好みで|好みで|お好みの|好みの|あれば|なければ|必要なら|必要に応じて|余裕が|場合|気になる|足りなければ|物足りなければ)")


def _conditional_marker(items: list[Item], index: int, text: str) -> str:
    """"sentence" for a condition that governs the rest of the sentence (もし…ければ, 〜場合),
    "clause" for an option that covers its own clause (お好みで, あれば), "" for none."""
    item = items[index]
    if item.surface in ("もし", "もしも"):
        return "sentence"
    rest = item.surface + "".join(i.surface for i in items[index + 1:index + 4])
    if item.surface in ("お好み", "好み"):
        return "clause"
    if _CONDITIONAL_PATTERNS.match(rest) and item.kind in (ItemKind.WORD, ItemKind.VERB, ItemKind.AUXILIARY):
        return "sentence" if rest.startswith(("場合", "必要なら", "気になる", "足りなければ", "物足りなければ")) else "clause"
    if item.surface in ("あれ", "なけれ") and index + 1 < len(items) and items[index + 1].surface == "ば":
        return "clause"
    if item.surface.endswith("ければ") or (item.surface.endswith("けれ") and index + 1 < len(items) and
                                          items[index + 1].surface == "ば"):
        return "sentence"
    if item.surface == "場合":
        return "sentence"
    if item.surface == "なら" and index > 0:
        return "sentence"
    return ""


_COMMENT_ENDINGS = re.compile(
    r"(美味しい|おいしい|美味しく|旨い|うまい|綺麗|きれい|らしい|でしょう|かも|良い|よい|いい|ok|OK|オッケー|です|でした|だった|"
    r"おすすめ|オススメ|お勧め|注意|大丈夫|なんとかなる|なんとかなります|便利|簡単|ポイント|コツ|気をつけ|気を付け|可能|可|ません|"
    r"かった|ました|ている|ています|ていた|でも|大変)[。！？!?．.…ー〜♪☆★\s]*$")
_COMMENT_ANYWHERE = re.compile(r"(今回は|今回|私は|我が家|ので|ため|から、|と良い|とよい|といい|ても良い|てもよい|てもいい|"
                               r"ても美味しい|てもおいしい|がおすすめ|がオススメ|に注意|気をつけ|気を付け|らしい|忘れに|忘れずに|"
                               r"のがコツ|のがポイント|大変|好きな|美味しい|おいしい|大丈夫|できます|できる|保存|日持ち)")


_DECISIVE_COMMENT = re.compile(
    r"(美味しい|おいしい|美味しく|旨い|うまい|綺麗|きれい|らしい|でしょう|かも|かもしれません|おすすめ|オススメ|お勧め|注意|"
    r"大丈夫|なんとかなる|なんとかなります|便利|簡単|ても(良い|よい|いい|OK|ok|可)(です)?|と(良い|よい|いい)(です)?|"
    r"ば(良い|よい|いい)(です)?|ている|ています|ていた|ておく(と|の)(が)?(良い|よい|いい)|(美味しく|おいしく)(なる|なります)|"
    r"保存(でき|し)(ます|る)|(でき|出来)ます|(に|く)なります|ても[◎○◯]|の(が|は)(ポイント|コツ)|"
    r"ないで(ください|下さい|ね)|ないこと|ないように(しましょう|してください|注意))[。！？!?．.…ー〜♪☆★\s]*$")


def _commentary_predicate(items: list[Item], text: str) -> bool:
    return bool(_COMMENT_ENDINGS.search(text) or _COMMENT_ANYWHERE.search(text))


@dataclass(frozen=True)
class ExclusionDecision:
    reason: Exclusion | None
    note: str


_NOT_PROCEDURE = re.compile(r"^(完成|出来上がり|できあがり|出来あがり|でき上がり|焼き上がり|焼きあがり|仕上がり|召し上がれ|"
                            r"めしあがれ|いただきます|おしまい|終わり|以上|盛り付けて完成)")
_NOT_PROCEDURE_END = re.compile(r"(完成|出来上がり|できあがり|出来あがり|でき上がり|焼き上がり|焼きあがり|仕上がり|"
                                r"召し上がれ|めしあがれ|ば完成|で完成|の完成)(です|!|！|。|です。|♪|☆|\s)*$")
_MAKE_DISH = re.compile(r"(を作る|を作ります|を作ろう|を作りましょう|の作り方|を作っていきます|を仕上げる)[。!！]*$")
_REFERENCE = re.compile(r"(参照|参考に|レシピID|レシピid|ID:|ID：|こちらのレシピ|別レシピ|過去のレシピ|のレシピで|のレシピを|"
                        r"レシピはこちら|詳しくは)")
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
    if _REFERENCE.search(text):
        return ExclusionDecision(Exclusion.REFERENCE, "refers to another recipe or page")
    if result.tasks:
        if result.conditional:
            return ExclusionDecision(Exclusion.CONDITIONAL, "its only actions are optional or conditional")
        if text.lstrip().startswith(("※", "★", "☆")) and result.commentary:
            return ExclusionDecision(Exclusion.COMMENT, "advice in a note")
        return ExclusionDecision(None, "")
    if _NOT_PROCEDURE.search(text) or _NOT_PROCEDURE_END.search(text) or _MAKE_DISH.search(text):
        return ExclusionDecision(Exclusion.NOT_PROCEDURE, "names the dish or its completion, no action")
    if result.conditional:
        return ExclusionDecision(Exclusion.CONDITIONAL, "its only actions are optional or conditional")
    if result.commentary or not result.had_verbs:
        return ExclusionDecision(Exclusion.COMMENT, "a remark, advice or the author's experience, no action")
    return ExclusionDecision(Exclusion.NO_COOKING, "no cooking operation the robot can carry out")
