"""Morphemes + vocabulary + the recipe's own ingredients -> motion codes per sentence.

Extraction finds, in text order, every span of a sentence that is a motion
code: vocabulary words (longest match across tokens, on UniDic lemma keys or
on the joined spelling), the recipe's own ingredients (full names, and short
mentions that resolve to them: 肉 for 鶏もも肉), ingredient group marks (＊,
◎, (A), 【A】, ソースの材料) expanded to their members, references to earlier
steps (2を, (1)の, ②の) as ``@N``, and numbers with S units (3分, 180度, 2回).
Quantities (大さじ1, 100g) and bracketed asides ((なければ…)) give no codes.

The result is a stream of :class:`Item` values, one per code, verb, particle
or other word, that sequencing turns into tasks.
"""

from __future__ import annotations

import dataclasses
import functools
import re
from dataclasses import dataclass
from pathlib import Path

from kitchen_planner.analysis.inference import NOT_THINGS, default_heads, infer_noun
from kitchen_planner.analysis.measures import SUnits, s_units, step_quantity_pattern
from kitchen_planner.analysis.kana_verbs import homophone_verbs
from kitchen_planner.analysis.morphology import (compound_verb_spellings, is_hiragana_only, kana_spelling, reading_fits,
                                                 reading_spellings, spelled_in_kana,
                                                 tokenize, tokenize_word, word_keys)
from kitchen_planner.analysis.namecache import food_tails, mention_runs
from kitchen_planner.analysis.phrases import default_phrases
from kitchen_planner.analysis.reader import LEADING_MARKS
from kitchen_planner.analysis.textnorm import fold_width
from kitchen_planner.types import Item, ItemKind, SentenceCodes, Code, CodeMatch, CodeType, Morpheme, Recipe, Role, VocabEntry
from kitchen_planner.analysis.vocabulary import (Vocabulary, cached_derivation, content_digest, stamped_digest,
                                                 surface_key)
from kitchen_planner.analysis.fastvalues import builder

# The values a sentence makes by the hundred, built without their __init__'s per-field __setattr__ (same values).
_item, _code, _code_match, _morpheme = builder(Item), builder(Code), builder(CodeMatch), builder(Morpheme)

# ---------------------------------------------------------------------------
# The recipe's own vocabulary

@functools.lru_cache(maxsize=1)
def _food_hints() -> tuple[tuple[str, ...], tuple[str, ...]]:
    """(A hints, F endings) of the food_hints phrase table: a recipe's own sauce is F (spec section 1)."""
    table = default_phrases()["food_hints"]
    return table.patterns("A"), table.patterns("F")


@dataclass(frozen=True)
class RecipeWord:
    """One of the recipe's ingredients as a word of its own vocabulary."""

    name: str  # the listed name, cleaned of brackets and marks
    keys: tuple[str, ...]
    code_type: CodeType
    vocab_id: int
    index: int  # position in the ingredient list
    groups: tuple[str, ...]


@dataclass(frozen=True)
class Lexicon:
    """The recipe's ingredient list as vocabulary, with its groups."""

    words: tuple[RecipeWord, ...]
    groups: tuple[tuple[str, tuple[int, ...]], ...]  # group mark or name -> word indexes, list order

    def group(self, name: str) -> tuple[RecipeWord, ...] | None:
        for group_name, members in self.groups:
            if group_name == name:
                return tuple(self.words[i] for i in members)
        return None

    @functools.cached_property
    def hiragana_words(self) -> tuple[RecipeWord, ...]:
        """The words written in hiragana only, longest first (searched in each sentence's text)."""
        return tuple(w for w in sorted(self.words, key=lambda w: -len(w.name)) if _HIRAGANA_NAME.match(w.name))

    @functools.cached_property
    def group_patterns(self) -> tuple[tuple[str, re.Pattern], ...]:
        """(group name, its pattern in a sentence), longest name first: a one-letter mark (A) stands alone."""
        patterns = []
        for name in sorted((name for name, _ in self.groups), key=len, reverse=True):
            pattern = re.escape(name)
            if len(name) == 1 and name.isascii() and name.isalpha():
                pattern = rf"(?<![A-Za-z]){pattern}(?![A-Za-z])"
            elif name in _heading_words():
                pattern = rf"{pattern}(?!に)"  # 仕上げにごまをふる: the adverb 'as a finish', not the group 〈仕上げ〉
            patterns.append((name, re.compile(pattern)))
        return tuple(patterns)


@functools.lru_cache(maxsize=65536)
def clean_ingredient_name(name: str) -> str:
    name = fold_width(name)
    name = re.sub(r"[(\[（【「][^)\]）】」]*[)\]）】」]", "", name)
    name = name.strip(" " + LEADING_MARKS + fold_width(LEADING_MARKS))
    return name.strip()


@functools.lru_cache(maxsize=65536)  # ingredient names repeat from recipe to recipe (塩, 砂糖, 豚肉)
def classify_food(name: str, vocabulary: Vocabulary) -> tuple[CodeType, int]:
    """A or F for an ingredient name: the vocabulary's answer, else its longest known ending's, else its
    head in vocab/sources/heads.tsv (A and F rows), else the food_hints phrase table."""
    for entry in vocabulary.lookup_word(name):
        if entry.type in (CodeType.A, CodeType.F):
            return entry.type, entry.id
    keys = word_keys(name)
    for size in range(len(keys) - 1, 0, -1):  # the longest suffix the database knows: 薄口しょうゆ -> しょうゆ
        suffix_surface = _suffix_surface(name, size)
        for entry in vocabulary.lookup_word(suffix_surface) if suffix_surface else ():
            if entry.type in (CodeType.A, CodeType.F):
                return entry.type, -1
    for head, code_type in default_heads():  # the head of a compound: 合いびき肉 F, えごま油 A
        if code_type in (CodeType.A, CodeType.F) and len(name) > len(head) and name.endswith(head):
            return code_type, -1
    a_hints, f_endings = _food_hints()
    if name.endswith(f_endings):
        return CodeType.F, -1
    if any(hint in name for hint in a_hints):
        return CodeType.A, -1
    return CodeType.F, -1


def _suffix_surface(name: str, size: int) -> str:
    morphemes = tokenize_word(name)
    if size > len(morphemes):
        return ""
    return "".join(m.surface for m in morphemes[-size:])


@functools.lru_cache(maxsize=4)
def _cookware_heads(vocabulary: Vocabulary) -> dict[str, tuple[tuple[str, VocabEntry], ...]]:
    """Per bare head noun (袋, プレート) the E/U/T forms of the vocabulary that end with it (ポリ袋, ホットプレート),
    where the vocabulary does not know the head itself (容器 of 耐熱容器 is a word of its own, matched as one)."""
    heads: dict[str, list[tuple[str, VocabEntry]]] = {}
    for code_type in (CodeType.E, CodeType.U, CodeType.T):
        for entry in vocabulary.entries(code_type):
            for form in (entry.word, *entry.variants):
                head = _compound_head(fold_width(form))
                if head and not vocabulary.lookup_word(head):
                    heads.setdefault(head, []).append((fold_width(form), entry))
    return {head: tuple(forms) for head, forms in heads.items()}


_KANJI_ENDING = re.compile(r"[\u4e00-\u9fff]+$")


def _compound_head(form: str) -> str:
    """The head noun a compound cookware word ends with: its last token where UniDic splits it (ホット|プレート:
    プレート), else its kanji ending where that alone is a common noun (ポリ袋: 袋); '' for a word of one piece
    (フライパン) and for heads that are verb stems (型抜き: 抜き), one kana (マグ: グ) or left by a one-character
    modifier."""
    tokens = tokenize_word(form)
    if len(tokens) >= 2:
        last = tokens[-1]
        head = last.surface if last.pos1 == "名詞" and last.pos2 == "普通名詞" and tokens[-2].pos1 != "接頭辞" and \
            (not _is_katakana(last.surface) or len(last.surface) >= 3) else ""  # スパ|テラ is one loanword
    else:
        kanji = _KANJI_ENDING.search(form)
        head = ""
        if kanji is not None:
            for size in range(min(len(kanji.group()), len(form) - 1), 0, -1):
                ending = form[-size:]
                pieces = tokenize_word(ending)
                if len(pieces) == 1 and pieces[0].pos1 == "名詞" and pieces[0].pos2 == "普通名詞":
                    head = ending
                    break
    if not head or is_hiragana_only(head[-1]) or len(head) == 1 and not _KANJI_ENDING.match(head) or \
            len(form) - len(head) < 2:
        return ""  # also 楊枝, 鉄板, お玉: a one-character modifier makes one word, not a kind of 枝, 板 or 玉
    return head


def named_cookware_heads(texts, vocabulary: Vocabulary) -> dict[str, VocabEntry]:
    """The bare heads that stand, in these texts, for cookware the texts also name in full: 袋 for the ポリ袋 of
    「ポリ袋に粉を入れ、袋の上から揉む」, プレート for a ホットプレート.  A head whose named forms are of two
    code types is left out (it could be either)."""
    joined = "\n".join(fold_width(text) for text in texts)
    named: dict[str, VocabEntry] = {}
    for head, forms in _cookware_heads(vocabulary).items():
        if head not in joined:
            continue
        entries = [entry for form, entry in forms if form in joined]
        if entries and len({entry.type for entry in entries}) == 1:
            named[head] = entries[0]
    return named


def build_lexicon(recipe: Recipe, vocabulary: Vocabulary) -> Lexicon:
    words = []
    groups: dict[str, list[int]] = {}
    for ingredient in recipe.ingredients:
        name = clean_ingredient_name(ingredient.name)
        if not name:
            continue
        code_type, vocab_id = classify_food(name, vocabulary)
        index = len(words)
        words.append(RecipeWord(name=name, keys=word_keys(name), code_type=code_type, vocab_id=vocab_id,
                                index=index, groups=ingredient.groups))
        for group in ingredient.groups:
            groups.setdefault(fold_width(group), []).append(index)
    for label, indexes in _packet_labels(recipe).items():
        if len(indexes) == 1 and label not in groups and indexes[0] < len(words):
            groups[label] = indexes  # 白袋 for しょうが・にんにくペースト（白袋）: a group of one (spec section 2)
    return Lexicon(words=tuple(words), groups=tuple((k, tuple(v)) for k, v in groups.items()))


#: A packet label in an ingredient's brackets (meal kits: 回鍋肉のたれ（赤袋）, ブロッコリー（冷凍・緑袋）): a word ending
#: in 袋 or パック, a number or circled number after it allowed (具材パック①, folded to 具材パック1).
_PACKET_LABEL = re.compile(r"^[^\s()（）]{1,6}(?:袋|パック)\d?$")
_BRACKETED = re.compile(r"[(（]([^()（）]+)[)）]")


def _packet_labels(recipe: Recipe) -> dict[str, list[int]]:
    """Packet labels of the ingredient list, each with the indexes (among the named ingredients) that carry it."""
    labels: dict[str, list[int]] = {}
    index = 0
    for ingredient in recipe.ingredients:
        if not clean_ingredient_name(ingredient.name):
            continue
        for inner in _BRACKETED.findall(fold_width(ingredient.name)):
            for part in re.split(r"[・、,/]", inner):
                if _PACKET_LABEL.match(part.strip()):
                    labels.setdefault(part.strip(), []).append(index)
        index += 1
    return labels


# ---------------------------------------------------------------------------
# The sentence stream


_CIRCLED_RUN = re.compile(r"[\u2460-\u2473\u2776-\u277f]{2,}")


def _separate_circled(text: str) -> str:
    """①②を -> ①、②を: width folding would make the run one number (12)."""
    return _CIRCLED_RUN.sub(lambda m: "、".join(m.group(0)), text)


_ASIDE = re.compile(r"\(([^()]*)\)")
_QUOTED = re.compile(r"「[^「」]{1,15}」")
_LENTICULAR = re.compile(r"【([^】]+)】")
_QUANTITY = step_quantity_pattern()
#: Amounts that are no duration though they hold 分 (spec 3a rule 7: quantities and sizes are not S): a fraction
#: (3分の1, 三分の一: a third of it) and an old length (1寸5分, 2寸角: 寸 and its tenth 分, old cookbooks' cut sizes).
# (the lookahead first is the same pattern, every match starting so: it lets the engine leave other positions at once)
_FRACTION_OR_LENGTH = re.compile(r"(?=\d)(?:(?<![\d.])\d+\s*分\s*の\s*(?:\d+|[一二三四五六七八九十]+)|(?<![\d.])\d+寸(?:\d+分)?)")
_DIGIT = re.compile(r"\d")  # the S-number, quantity and step-reference patterns all need one (\d, as they write it)
_GODAN_FROM_RENYOU = {"い": "う", "き": "く", "ぎ": "ぐ", "し": "す", "ち": "つ", "に": "ぬ", "び": "ぶ", "み": "む", "り": "る"}
_RENYOU_ENDINGS = set(_GODAN_FROM_RENYOU) | set("えけげせてねべめれぜでじ")
_HALF = "半"
#: After a duration, these make it a point in time (1時間前に冷蔵庫から出す: an hour before), no S code (rule 7).
_BEFOREHAND = ("前に", "まえに", "前から", "まえから")
_DRAWN_OUT = ("〜", "～", "~", "ー", "っ", "ッ")  # marks that draw out a sound word (じゅわ〜っと), split off by UniDic
_DRAWN_MARKS = ("〜", "～", "~", "ー")
_KANA_WORD = re.compile("[\u3041-\u3096\u30a1-\u30fa]+[〜～~ー]*")


def _drawn_out_sound_word(morphemes, start: int) -> bool:
    """Whether a kana word drawn out by a mark and closed by っと starts at ``start``: kana (ジュワ, じゅ, さ〜), then
    〜/ー (in the word or after it), っ/ッ and と (ジュワ|〜|っ|と, さ〜|っ|と)."""
    morpheme = morphemes[start]
    surface = morpheme.surface
    if not _KANA_WORD.fullmatch(surface) or morpheme.pos1 not in ("名詞", "記号", "助詞", "感動詞") or \
            morpheme.pos1 == "助詞" and morpheme.pos2 not in ("終助詞", "間投助詞"):
        return False  # (not a case particle drawn out: 玉ねぎを〜っと)
    end = start + 1
    drawn = surface.endswith(_DRAWN_MARKS)
    while end < len(morphemes) and morphemes[end].surface in _DRAWN_MARKS:
        drawn, end = True, end + 1
    return drawn and end + 1 < len(morphemes) and morphemes[end].surface in ("っ", "ッ") and \
        morphemes[end + 1].surface == "と"
# A step reference's parts: its label (手順2), a number no other number, date or word runs into, and the particle
# after it (2の鍋, 1〜3を).
_STEP_LABEL = r"(?:手順|工程|ステップ)"
_STEP_NUMBER_START = r"(?<![\d./:〜\-a-zA-Z])"
_STEP_FOLLOWER = r"(?=\s*(?:の|を|に|へ|で|と|は|も|が|、|,|$))"
# (the lookahead first is the same pattern, every match starting so: it lets the engine leave other positions at once)
_STEP_RANGE = re.compile(r"(?=[手工ス]|\d)" + _STEP_LABEL + "?" + _STEP_NUMBER_START + r"(\d{1,2})\s*[〜～~]\s*(\d{1,2})"
                         + _STEP_FOLLOWER)  # 1〜3を: steps 1, 2 and 3
_STEP_REF = re.compile(r"(?=[手工ス]|\d)(?:" + _STEP_LABEL + r"\s*(\d{1,2})|" + _STEP_NUMBER_START + r"(\d{1,2})" + _STEP_FOLLOWER
                       + ")")


@dataclass(frozen=True)
class _Rules:
    """The phrase tables extraction reads (vocab/phrases), turned into matchers once."""

    word_duration: re.Pattern  # 一晩, 半日, 数回: S codes without a number (durations and counts)
    tenths: re.Pattern  # 8分立て, 7分目: a number of tenths before 分, no duration
    counted_verbs: re.Pattern  # 3枚におろす, 2度揚げ: a verb that holds its number
    quantity_before: re.Pattern  # 大さじ before a number: a quantity, not S
    group_tails: tuple[str, ...]  # Aの調味料: still the group
    places_on_food: frozenset[str]  # 豆腐の上に: a destination
    sequence_verbs: frozenset[str]  # 続いて, 改めて: no task
    not_s_adverbs: frozenset[str]  # まず, たっぷり: adverbs that are no S code (spec 3a rule 7)
    food_parts: frozenset[str]  # 軸, かさ, 皮目: a part of a food named alone is an F code
    not_parts: tuple[str, ...]  # かさが減る: the word means something else there
    part_regions: frozenset[str]  # 茎の部分: a noun after a part's の that still names the part
    group_mark_neighbours: frozenset[str]  # ☆を, ※印の: a mark with one of these beside it is a group mark
    intransitive_forms: tuple[str, ...]  # 割れた: an intransitive verb UniDic files under the transitive's lemma


@functools.lru_cache(maxsize=1)
def _rules() -> _Rules:
    book = default_phrases()
    word_s = f"{book['word_durations'].alternation()}|{book['word_counts'].alternation()}"
    return _Rules(word_duration=re.compile(f"(?:{word_s})"),
                  counted_verbs=re.compile(rf"(?<![\d.])\d(?:{book['counted_verbs'].alternation()})"),  # (one digit:
                  # 180度揚げ油 is a temperature)
                  tenths=re.compile(rf"(?<![\d.])\d+(?:\s*[〜\-]\s*\d+)?(?!{book['tenths_words'].alternation('minutes')})"
                                    rf"(?={book['tenths_words'].alternation('degree', 'fill')})"),
                  quantity_before=re.compile(rf"(?:{book['quantity_prefixes'].alternation()})\s*$"),
                  group_tails=book["group_tails"].patterns(),
                  places_on_food=frozenset(book["places_on_food"].patterns()),
                  sequence_verbs=frozenset(book["sequence_verbs"].patterns()),
                  not_s_adverbs=_with_kana_spellings(book["not_s_adverbs"].patterns()),
                  food_parts=frozenset(book["food_parts"].patterns("part")),
                  not_parts=book["food_parts"].patterns("not_part"),
                  part_regions=frozenset(book["food_parts"].patterns("region")),
                  group_mark_neighbours=frozenset(book["group_mark_neighbours"].patterns()),
                  intransitive_forms=book["intransitive_forms"].patterns())

_NOTE_MARKS = "※★☆"


@dataclass
class _Span:
    start: int
    end: int
    kind: str  # aside, number, quantity, ref, group
    codes: tuple[Code, ...] = ()
    via: str = ""


def _special_spans(text: str, lexicon: Lexicon, step_count: int, units: SUnits,
                   cookware_readings: _KanaReadings | None = None,
                   kana_compounds: dict[str, str] | None = None) -> list[_Span]:
    spans: list[_Span] = []
    numbered = text if _DIGIT.search(text) else ""  # what the number patterns search: each needs a digit

    def free(start: int, end: int) -> bool:
        return all(end <= s.start or start >= s.end for s in spans)

    def bracketed(match, inner: str, is_reference: bool) -> _Span:
        """(2) or 【3】 is a step reference, (A) or 【A】 a group, anything else an aside that gives no codes."""
        if is_reference:
            ref = int(inner)
            return _Span(match.start(), match.end(), "ref",
                         (_code(CodeType.F, -1, f"@{ref}", match.group(0), ref=ref, start=match.start()),), "reference")
        members = lexicon.group(inner)
        if members is not None and not (len(members) == 1 and text[:match.start()].endswith(members[0].name)):
            # (a group of one right after its member's name, グラニュー糖（黄袋）, is the list's label repeated)
            members, end = _left_out_of_group(text, match.end(), members)
            members, end = _named_members(text, end, members)
            end = _after_group_tail(text, end)
            codes = tuple(_code(w.code_type, w.vocab_id, w.name, match.group(0), start=match.start()) for w in members)
            return _Span(match.start(), end, "group", codes, "group")
        return _Span(match.start(), match.end(), "aside")

    if "「" in text:
        for match in _QUOTED.finditer(text):  # 「まぜる」キー: the name of a control, no code
            if text.startswith(_control_names(), match.end()):
                spans.append(_Span(match.start(), match.end(), "aside"))
    for match in _ASIDE.finditer(text):
        inner = match.group(1).strip()
        spans.append(bracketed(match, inner, inner.isdigit()))
    for match in _LENTICULAR.finditer(text):
        if not free(match.start(), match.end()):
            continue
        inner = fold_width(match.group(1).strip())  # 【3】の豚肉: a step reference in lenticular brackets
        spans.append(bracketed(match, inner, inner.isdigit() and 1 <= int(inner) <= max(step_count, 1)))
    for match in _rules().counted_verbs.finditer(numbered):  # 3枚におろす: read as words (a V form), no number span
        spans.append(_Span(match.start(), match.end(), "verb-number"))
    for match in _FRACTION_OR_LENGTH.finditer(numbered):
        spans.append(_Span(match.start(), match.end(), "quantity"))
    for match in _rules().tenths.finditer(numbered):  # 8分立て, 7分目まで: tenths, not minutes (the number only:
        if free(match.start(), match.end()):  # 分立てにする stays a V form)
            spans.append(_Span(match.start(), match.end(), "quantity"))
    for match in units.compound_duration_pattern.finditer(numbered):  # 1分30秒: one duration, not 30秒 alone
        parts = units.compound_duration(match.group(0))
        if parts and free(match.start(), match.end()) and not _rules().quantity_before.search(text[:match.start()]):
            spans.append(_Span(match.start(), match.end(), "number",
                               (_code(CodeType.S, -1, "".join(number + unit for number, unit in parts),
                                     match.group(0), role=Role.MODIFIER, start=match.start()),), "number"))
    for match in units.number_pattern.finditer(numbered):
        if not free(match.start(), match.end()) or _rules().quantity_before.search(text[:match.start()]):
            continue
        unit = units.headword(match.group(3))
        number = match.group(1) + (f"〜{match.group(2)}" if match.group(2) else "")
        word = f"{number}{unit}"
        end = match.end()
        if text.startswith(_HALF, end) and units.seconds(unit) is not None:
            word, end = word + _HALF, end + len(_HALF)  # 1分半: a duration and a half
        if units.seconds(unit) is not None and text.startswith(_BEFOREHAND, end + (text[end:end + 1] in " \u3000")):
            spans.append(_Span(match.start(), end, "quantity"))  # 1時間前に出す: a point in time, not how long
            continue
        spans.append(_Span(match.start(), end, "number",
                           (_code(CodeType.S, -1, word, text[match.start():end], role=Role.MODIFIER,
                                 start=match.start()),), "number"))
    for match in _rules().word_duration.finditer(text):
        if free(match.start(), match.end()):
            spans.append(_Span(match.start(), match.end(), "number",
                               (_code(CodeType.S, -1, match.group(0), match.group(0), role=Role.MODIFIER,
                                     start=match.start()),), "number"))
    for match in _QUANTITY.finditer(numbered):
        if free(match.start(), match.end()):
            spans.append(_Span(match.start(), match.end(), "quantity"))
    for match in _STEP_RANGE.finditer(numbered):  # spec 3a rule 10: each step of the range, as written
        first, last = int(match.group(1)), int(match.group(2))
        if free(match.start(), match.end()) and 1 <= first < last <= max(step_count, 1):
            spans.append(_Span(match.start(), match.end(), "ref",
                               tuple(_code(CodeType.F, -1, f"@{ref}", match.group(0), ref=ref, start=match.start())
                                     for ref in range(first, last + 1)), "reference"))
    for match in _STEP_REF.finditer(numbered):
        number_text = match.group(1) or match.group(2)
        start = match.start(1) if match.group(1) else match.start(2)
        end = match.end()
        if not free(start, end) or (match.group(2) and _rules().quantity_before.search(text[:start])):
            continue
        ref = int(number_text)
        if ref < 1 or ref > max(step_count, 1):
            continue
        spans.append(_Span(match.start(), end, "ref",
                           (_code(CodeType.F, -1, f"@{ref}", match.group(0), ref=ref, start=match.start()),),
                           "reference"))
    spans.extend(_group_spans(text, lexicon, free))
    spans.extend(_hiragana_ingredient_spans(text, lexicon, free))
    if cookware_readings and cookware_readings.entries:
        spans.extend(_kana_cookware_spans(text, cookware_readings, free))
    if kana_compounds and _KANA_RUN.search(text):
        spans.extend(_kana_compound_spans(text, kana_compounds, free))
    spans = [span for span in spans if span.kind != "verb-number"] if numbered else spans
    spans.sort(key=lambda s: s.start)
    return spans


_HIRAGANA_NAME = re.compile(r"^[\u3041-\u309fー]{2,}$")
_KATAKANA_NAME = re.compile(r"^[\u30a1-\u30faー・]{3,}$")  # UniDic may split an unknown one into an adverb and a mark
_PARTICLE_AFTER = "とにをはもでのや、,・"


def _hiragana_ingredient_spans(text: str, lexicon: Lexicon, free) -> list[_Span]:
    """A listed ingredient written in hiragana and fused by UniDic with the particle after it
    (ずんだに -> ずん + だに, かぶと -> 兜): found in the text itself, before tokenising."""
    spans = []
    for word in lexicon.hiragana_words:
        start = text.find(word.name)
        while start >= 0:
            end = start + len(word.name)
            before = text[start - 1] if start else ""
            after = text[end] if end < len(text) else ""
            if after in _PARTICLE_AFTER and not ("\u3041" <= before <= "\u309f") and free(start, end):
                code = _code(word.code_type, word.vocab_id, word.name, word.name, start=start)
                spans.append(_Span(start, end, "ingredient", (code,), "ingredient"))
            start = text.find(word.name, end)
    return spans


#: A kana word begins a phrase after these (or at the sentence's start): a space, a comma, a bracket.
_PHRASE_OPENERS = " \u3000、，,。（(「『【・"
_KANA_RUN = re.compile(r"[\u3041-\u309fー]{3,}")


def _kana_cookware_spans(text: str, readings: _KanaReadings, free) -> list[_Span]:
    """Cookware and tools written in hiragana at the start of a phrase, by their reading (spec section 1:
    天板/てんぱん, お皿/おさら are one word), where UniDic splits the kana otherwise (て|ん|ぱん, お|さらに):
    the longest reading the phrase begins with, followed by a particle, a comma or the phrase's end."""
    spans = []
    for run in _KANA_RUN.finditer(text):
        start = run.start()
        if start and text[start - 1] not in _PHRASE_OPENERS:
            continue  # after a kanji or katakana: okurigana or the tail of another word
        if text[start:start + 3] not in readings.openings:
            continue  # (no spelling begins so: every one has three kana or more)
        for size in range(min(readings.longest, len(run.group(0))), 2, -1):
            entry = readings.entries.get(text[start:start + size])
            end = start + size
            after = text[end] if end < len(text) else ""
            if entry is not None and (after in _PARTICLE_AFTER or after in " \u3000。") and free(start, end):
                code = _code(entry.type, entry.id, entry.word, text[start:end], start=start)
                spans.append(_Span(start, end, "ingredient", (code,), "vocab"))
                break
    return spans


def _with_kana_spellings(words) -> frozenset[str]:
    """``words`` and the hiragana spelling of each that has kanji (再び → ふたたび, 一旦 → いったん): a phrase
    table's word written in hiragana is the same word (spec section 1)."""
    return frozenset((*words, *(spelled for word in words if len(spelled := kana_spelling(word)) >= 2)))


def _kana_compound_spans(text: str, compounds: dict[str, str], free) -> list[_Span]:
    """Compound verbs of the V table written in hiragana (まわしいれる, わりいれて, ながしいれ): UniDic splits them
    into other words (まわし|いれる, わりい|れる), so each is found in the text, longest first, and read as the
    kanji form it spells (spec section 1: script variants are one word)."""
    if not _spelling_search(compounds)(text):
        return []  # no spelling in the text (most sentences): one scan, not a substring search per spelling
    spans = []
    for spelling in sorted((s for s in compounds if s in text), key=len, reverse=True):
        start = text.find(spelling)
        while start >= 0:
            end = start + len(spelling)
            if free(start, end) and not any(s.start < end and start < s.end for s in spans):
                spans.append(_Span(start, end, "verb", via=compounds[spelling]))
            start = text.find(spelling, end)
    return spans


_SPELLING_SEARCH: list = [(None, None)]  # (the spellings' dict, the search of their alternation), the last asked for


def _spelling_search(spellings: dict[str, str]):
    """The ``search`` of an alternation of ``spellings``' keys (a match wherever one occurs), made once per dict
    (replaced whole, so no thread reads one dict's search for another's)."""
    found = _SPELLING_SEARCH[0]
    if found[0] is not spellings:
        alternation = "|".join(re.escape(s) for s in sorted(spellings, key=len, reverse=True)) or "(?!)"
        found = _SPELLING_SEARCH[0] = (spellings, re.compile(alternation).search)
    return found[1]


@functools.lru_cache(maxsize=8)
def _kana_compounds(vocabulary: Vocabulary) -> dict[str, str]:
    """Hiragana spelling -> kanji form, for the compound verbs of the V table (回し入れる: まわしいれる and its 連用形
    まわしいれ -> 回し入れ), where the kanji form UniDic reads as one verb."""
    found: dict[str, str] = {}
    for entry in vocabulary.entries(CodeType.V):
        for form in (entry.word, *entry.variants):
            spellings = compound_verb_spellings(form)
            if len(spellings) == 2:
                found.setdefault(spellings[0][0], spellings[0][1])
                found.setdefault(spellings[1][0], spellings[1][1])
    return found


@dataclass(frozen=True)
class _KanaReadings:
    """Hiragana spellings of cookware and tools -> the one entry each names, with the longest spelling's length
    (characters) and every spelling's first three kana, so that a phrase start no spelling begins with is passed
    over at once."""
    entries: dict[str, VocabEntry]
    longest: int
    openings: frozenset[str]


@functools.lru_cache(maxsize=8)
def _cookware_readings(vocabulary: Vocabulary) -> _KanaReadings:
    """Hiragana spellings (three kana or more) of the E, U and T words, as written (てんぱん) or by UniDic's
    reading of a kanji form (お皿 → おさら), each naming one entry; a spelling two entries share names none."""
    found: dict[str, list[VocabEntry]] = {}
    for code_type in (CodeType.E, CodeType.U, CodeType.T):
        for entry in vocabulary.entries(code_type):
            for spelling in (entry.word, *entry.variants, *reading_spellings(entry)):
                if len(spelling) >= 3 and is_hiragana_only(spelling):
                    bucket = found.setdefault(spelling, [])
                    if entry not in bucket:
                        bucket.append(entry)
    named = {spelling: entries[0] for spelling, entries in found.items() if len(entries) == 1}
    return _KanaReadings(named, max(map(len, named), default=0), frozenset(spelling[:3] for spelling in named))


def _group_codes(lexicon: Lexicon, name: str, match) -> tuple[Code, ...]:
    members = lexicon.group(name) or ()
    return tuple(_code(w.code_type, w.vocab_id, w.name, match.group(0), start=match.start()) for w in members)


#: Brackets a group's name is written in, in a step as in the ingredient list (＜スープ＞の材料, 【A】を)
_GROUP_BRACKETS = frozenset({"<>", "＜＞", "【】", "〈〉", "《》", "()", "（）", "[]", "［］", "『』"})


def _group_spans(text: str, lexicon: Lexicon, free) -> list[_Span]:
    spans = []
    for name, pattern in lexicon.group_patterns:
        is_mark = len(name) == 1
        for match in pattern.finditer(text):
            start, end = match.start(), match.end()
            if 0 < start and end < len(text) and text[start - 1] + text[end] in _GROUP_BRACKETS:
                start, end = start - 1, end + 1  # ＜スープ＞の材料: the name in its brackets, then the tail
            if is_mark and name in _NOTE_MARKS and start == 0 and \
                    text[end:end + 1] not in _rules().group_mark_neighbours:
                continue  # a note mark opening a sentence (※ ...), not the group
            members = lexicon.group(name) or ()
            members, end = _left_out_of_group(text, end, members)
            members, end = _named_members(text, end, members)
            end = _after_group_tail(text, end)
            if not free(start, end):
                continue
            codes = tuple(_code(w.code_type, w.vocab_id, w.name, text[start:end], start=start) for w in members)
            spans.append(_Span(start, end, "group", codes, "group"))
    return spans


def _after_group_tail(text: str, end: int) -> int:
    """The end of a group mark's span with its tail (Aの調味料, 【A】の材料: still the group; group_tails.tsv)."""
    for tail in _rules().group_tails:
        if text.startswith(tail, end):
            return end + len(tail)
    return end


def _left_out_of_group(text: str, end: int, members):
    """【A】のみそ以外(の材料): the group but the one member named before 以外 (not_objects.tsv, except), and the
    span's new end; the members and ``end`` unchanged when no member is named so."""
    for found in (pattern.match(text, end) for pattern in _except_patterns()):
        if not found:
            continue
        named = surface_key(found.group(1))
        left = [w for w in members if surface_key(w.name) == named or surface_key(w.name).endswith(named)]
        if len(left) == 1 and len(members) > 1:
            return tuple(w for w in members if w is not left[0]), found.end()
    return members, end


def _named_members(text: str, end: int, members):
    """Aのグラニュー糖と水: a group mark, の and the names of some of its members names those members only, not
    the whole group (spec section 2); the members and the span's new end, else both unchanged.  A group of one
    (a packet label, 黄袋の片栗粉) and its member's name after の are one mention."""
    if not members or not text.startswith("の", end):
        return members, end
    spellings = _member_spellings(members)
    named, position, new_end = [], end + 1, end
    while True:
        word, size = next(((w, len(s)) for s, w in spellings if w not in named and text.startswith(s, position)),
                          (None, 0))
        after = position + size
        if word is None or after < len(text) and text[after] not in _PARTICLE_AFTER + "。":
            break  # no member here, or the name goes on as a longer word (Aの水 of 水分)
        named.append(word)
        new_end = after
        if text[after:after + 1] not in ("と", "、", "・"):
            break
        position = after + 1
    if not named:
        return members, end
    return tuple(w for w in members if w in named), new_end


def _member_spellings(members) -> list[tuple[str, object]]:
    """(spelling, member) for each member's name and each ending of it of 2+ characters that no other member's
    name ends with (Bのチーズ for ピザ用チーズ, Aのビネガー for 白ワインビネガー), longest first."""
    endings: dict[str, list] = {}
    for word in members:
        for size in range(2, len(word.name)):
            endings.setdefault(word.name[-size:], []).append(word)
    found = [(w.name, w) for w in members if w.name]
    found += [(text, words[0]) for text, words in endings.items() if len(words) == 1]
    return sorted(found, key=lambda pair: -len(pair[0]))


@functools.lru_cache(maxsize=1)
def _except_patterns() -> tuple[re.Pattern, ...]:
    """Per word of not_objects.tsv (except), the pattern of 〜の<member><word> after a group mark, compiled once."""
    return tuple(re.compile(r"の([^、。\s]{1,12}?)" + re.escape(word))
                 for word in default_phrases()["not_objects"].patterns("except"))


@functools.lru_cache(maxsize=1)
def _control_names() -> tuple[str, ...]:
    """Words after a quoted name that make it an appliance control's name (vocab/phrases/control_names.tsv)."""
    return tuple(default_phrases()["control_names"].patterns())


@functools.lru_cache(maxsize=1)
def _heading_words() -> frozenset[str]:
    """The heading words (vocab/phrases/headings.tsv), read once."""
    return frozenset(default_phrases()["headings"].patterns())


def _prefixes(sequences) -> frozenset:
    """Every non-empty prefix of every sequence (strings or key tuples)."""
    return frozenset(sequence[:size] for sequence in sequences for size in range(1, len(sequence) + 1))


def _names_the_dish(keys: tuple[str, ...], dish: str) -> bool:
    """A prefix of an ingredient's name that the recipe's title also contains (カレー of カレールウ in
    ポークカレー) names the dish being made: compounds are head-final, so the prefix is another thing."""
    spelled = surface_key("".join(keys))
    return len(spelled) >= 2 and spelled in dish


def _renyoukei(dictionary_form: str) -> str | None:
    """The 連用形 (焼く -> 焼き) of a verb in dictionary form, for tokens UniDic took as nouns."""
    if dictionary_form.endswith("する"):
        return dictionary_form[:-2] + "し"
    godan = {"う": "い", "く": "き", "ぐ": "ぎ", "す": "し", "つ": "ち", "ぬ": "に", "ぶ": "び", "む": "み", "る": "り"}
    morphemes = tokenize_word(dictionary_form)
    if not morphemes or morphemes[-1].pos1 != "動詞":
        return None
    last = morphemes[-1]
    if last.conj_type.startswith("下一段") or last.conj_type.startswith("上一段"):
        return dictionary_form[:-1]
    if last.conj_type.startswith("五段") and dictionary_form[-1] in godan:
        return dictionary_form[:-1] + godan[dictionary_form[-1]]
    return None


@functools.lru_cache(maxsize=8)
def vocabulary_s_units(vocabulary: Vocabulary) -> SUnits:
    """The S units of one vocabulary, computed once per vocabulary."""
    return s_units(vocabulary.entries(CodeType.S))


@functools.lru_cache(maxsize=1)
def _not_object_words() -> frozenset[str]:
    return frozenset(default_phrases()["not_objects"].patterns("along", "except", "purpose"))


@functools.lru_cache(maxsize=1)
def _measure_words() -> tuple[str, ...]:
    return default_phrases()["not_objects"].patterns("measure")


@functools.lru_cache(maxsize=1)
def _intransitive_verbs() -> frozenset[str]:
    return frozenset(default_phrases()["intransitive_verbs"].patterns())


@functools.lru_cache(maxsize=1)
def _absent_words() -> frozenset[str]:
    return frozenset(default_phrases()["not_objects"].patterns("absent"))


@functools.lru_cache(maxsize=1)
def _unused_verbs() -> tuple[str, ...]:
    return tuple(default_phrases()["not_objects"].patterns("unused"))


def _negated_use(morphemes: list[Morpheme], after: int, text: str) -> bool:
    """は/を and a negated verb of not_objects.tsv (unused) right after a thing (ラップはしないで, ホイルをかけずに)."""
    return after + 1 < len(morphemes) and morphemes[after].surface in ("は", "を") and \
        morphemes[after].pos1 == "助詞" and text.startswith(_unused_verbs(), morphemes[after + 1].start)


@functools.lru_cache(maxsize=1)
def _aspect_tails() -> frozenset[str]:
    return frozenset(default_phrases()["aspect_tails"].patterns("aspect"))


@functools.lru_cache(maxsize=1)
def _own_compounds() -> frozenset[str]:
    return frozenset(default_phrases()["own_compounds"].patterns("word"))


@functools.lru_cache(maxsize=1)
def _making_words() -> tuple[str, ...]:
    return default_phrases()["making_words"].patterns("making")


@functools.lru_cache(maxsize=1)
def _own_product_words() -> frozenset[str]:
    return frozenset(default_phrases()["making_words"].patterns("own"))


class Extractor:
    """Finds codes in sentences for one recipe (its lexicon) against one vocabulary."""

    def __init__(self, vocabulary: Vocabulary, recipe: Recipe):
        self.vocabulary = vocabulary
        self.recipe = recipe
        self.lexicon = build_lexicon(recipe, vocabulary)
        self.s_units = vocabulary_s_units(vocabulary)
        self.step_count = max((s.n for s in recipe.steps), default=0)
        self._renyou = _renyou_index(vocabulary)
        self._cookware_readings = _cookware_readings(vocabulary)
        self._kana_compounds = _kana_compounds(vocabulary)
        self._cookware_heads = named_cookware_heads((step.text for step in recipe.steps), vocabulary)
        # Index the recipe's words by their key sequences and by spelling.
        self._ingredient_by_keys: dict[tuple[str, ...], RecipeWord] = {}
        self._ingredient_by_spelling: dict[str, RecipeWord] = {}
        self._ingredient_by_entry: dict[tuple[CodeType, int], RecipeWord] = {}
        for word in self.lexicon.words:
            self._ingredient_by_keys.setdefault(word.keys, word)
            self._ingredient_by_spelling.setdefault(surface_key(word.name), word)
        for word in self.lexicon.words:  # 酒 written さけ: the listed 酒, not 鮭 (spec section 1: one word)
            spelled = kana_spelling(word.name)
            if len(spelled) >= 2 and is_hiragana_only(spelled):
                self._ingredient_by_spelling.setdefault(spelled, word)
            for entry in vocabulary.lookup_word(word.name):
                if entry.type in (CodeType.A, CodeType.F):
                    self._ingredient_by_entry.setdefault((entry.type, entry.id), word)
        self._partials = self._partial_mentions()
        self._partial_spellings = self._partial_spelling_mentions()
        self._ingredient_types = {w.name: w.code_type for w in self.lexicon.words}
        self._key_prefixes = _prefixes(tuple(self._ingredient_by_keys) + tuple(self._partials))
        self._spelling_prefixes = _prefixes(tuple(self._ingredient_by_spelling) + tuple(self._partial_spellings))
        self._sentence: tuple = ((), [], [], {})
        self._sentence_has_adverb = False  # whether a token of self._sentence's is an adverb (副詞)
        self._sentence_text = ""
        self._longest_name = max((len(surface_key(w.name)) for w in self.lexicon.words), default=0)
        self._starts: dict[tuple[str, str], bool] = {}  # (key, surface) -> _may_start_code, past its part of speech
        self._names_start: dict[tuple[str, str], bool] = {}  # (key, surface) -> a recipe name may start there

    def _food_mentions(self, morphemes, keys, surfaces, start):
        """The longest run of tokens from ``start`` (at most as long as the longest ingredient name) that
        names an ingredient in full, and the longest that is a short mention of exactly one; each as
        (tokens, word) or None.  A name is found by its key sequence, else by its folded spelling; runs
        stop growing as soon as no name starts with them, so the search is short at every token."""
        limit = self._longest_name
        opens = self._names_start.get((keys[start], surfaces[start]))
        if opens is None:  # whether a name's keys or spelling can start with this token, once per (key, surface)
            surface = surfaces[start]
            opens = self._names_start[keys[start], surface] = len(surface) <= limit and (
                (keys[start],) in self._key_prefixes or surface_key(surface) in self._spelling_prefixes)
        if not opens:
            return None, None  # the search below would stop at its first token (most tokens)
        full = partial = None
        key_run: tuple[str, ...] = ()
        joined = ""
        keys_open = spelling_open = True
        noun_start = morphemes[start].pos1 == "名詞"
        for index in range(start, len(surfaces)):
            joined += surfaces[index]
            if len(joined) > limit or not (keys_open or spelling_open):
                break
            size = index - start + 1
            if keys_open:
                key_run += (keys[index],)
                keys_open = key_run in self._key_prefixes
            spelled = surface_key(joined) if spelling_open else ""
            if spelling_open:
                spelling_open = spelled in self._spelling_prefixes
            word = (self._ingredient_by_keys.get(key_run) if keys_open else None) or \
                (self._ingredient_by_spelling.get(spelled) if spelling_open else None)
            if word is not None:
                full = (size, word)
            word = self._partials.get(key_run) if keys_open else None
            if word is None and spelling_open and (noun_start and morphemes[index].pos1 == "名詞" or
                                                   _KATAKANA_NAME.match(joined)):  # クック|ドゥ: a brand name
                word = self._partial_spellings.get(spelled)
            if word is not None:
                partial = (size, word)
        return full, partial

    def _partial_mentions(self) -> dict[tuple[str, ...], RecipeWord]:
        """Key sequences that are a proper suffix or prefix of exactly one ingredient's name."""
        found: dict[tuple[str, ...], list[RecipeWord]] = {}
        dish = surface_key(self.recipe.name)
        for word in self.lexicon.words:
            for run, is_prefix in mention_runs(word.name):  # suffixes on a noun, prefixes of nouns (namecache.py)
                if not (is_prefix and _names_the_dish(run, dish)):
                    found.setdefault(run, []).append(word)
        made = self._made_components()
        return {keys: words[0] for keys, words in found.items()
                if len({w.name for w in words}) == 1 and keys not in self._ingredient_by_keys and
                "".join(keys) not in made}

    def _partial_spelling_mentions(self) -> dict[str, RecipeWord]:
        """Spellings (2+ characters) that are a proper suffix or prefix of exactly one ingredient's name.

        Catches short mentions that tokenise unlike the full name (むね肉 for 鶏むね肉: 胸肉 vs 鶏胸 + 肉).
        """
        found: dict[str, list[RecipeWord]] = {}
        dish = surface_key(self.recipe.name)
        for word in self.lexicon.words:
            name = surface_key(word.name)
            for size in range(2, len(name)):
                found.setdefault(name[-size:], []).append(word)
                if name[:size] not in dish:  # カレー of カレールウ in ポークカレー: the dish, not the roux
                    found.setdefault(name[:size], []).append(word)
        full = {surface_key(w.name) for w in self.lexicon.words}
        made = self._made_components()
        return {text: words[0] for text, words in found.items()
                if len({w.name for w in words}) == 1 and text not in full and text not in made}

    def _made_components(self) -> frozenset[str]:
        """Food words of the vocabulary that the recipe says it makes (ソースを作る, たれ作り: vocab/phrases/
        making_words.tsv) or that head a step (「5. ソース」), spelled and keyed: a later short mention of
        one is that made intermediate, not the one ingredient whose name ends with it (中濃ソース)."""
        cached = self.__dict__.get("_made")
        if cached is not None:
            return cached
        texts = [fold_width(step.text) for step in self.recipe.steps]
        lines = {line.strip(" \u3000.．:：") for text in texts for line in text.splitlines()[:1]}
        endings = _making_words()
        made = set()
        for word in self.lexicon.words:
            for tail, spelled, keyed in food_tails(word.name, self.vocabulary):  # suffixes the vocabulary has
                if tail in lines or any(tail + ending in text for text in texts for ending in endings):
                    made.add(spelled)
                    made.add(keyed)
        self._made = frozenset(made)
        return self._made

    def _made_here(self, surface: str) -> bool:
        """The recipe says it makes this word (黒みつを作る, ドレッシング作り: vocab/phrases/making_words.tsv) and
        no ingredient line is named by it: the word is the recipe's own intermediate product (spec section 1)."""
        made = self.__dict__.setdefault("_made_words", {})
        if surface not in made:
            texts = self.__dict__.get("_step_texts")
            if texts is None:
                texts = self._step_texts = [fold_width(step.text) for step in self.recipe.steps]
            named = any(surface_key(w.name) == surface_key(surface) for w in self.lexicon.words)
            # a step headed by the word alone (「5. ソース」 then 「…ソースをかける」) makes it too (making_words.tsv)
            heads = {line.strip(" \u3000.．:：") for text in texts for line in text.splitlines()[:1]}
            # a generic sauce word no ingredient line holds (ソース, with no ソース among the ingredients) can only be
            # the recipe's own product (making_words.tsv, kind own)
            unlisted = surface in _own_product_words() and \
                not any(surface_key(surface) in surface_key(w.name) for w in self.lexicon.words)
            made[surface] = len(surface) > 1 and not named and \
                (unlisted or surface in heads or
                 any(surface + ending in text for text in texts for ending in _making_words()))
        return made[surface]

    # -- public ------------------------------------------------------------

    def extract(self, sentence: str) -> SentenceCodes:
        text = fold_width(_separate_circled(sentence))
        spans = _special_spans(text, self.lexicon, self.step_count, self.s_units, self._cookware_readings,
                               self._kana_compounds)
        morphemes: list[Morpheme] = []
        special: dict[int, _Span] = {}
        position = 0
        after_span = False
        for span in spans:
            if span.start > position:
                morphemes.extend(_tokenize_piece(text[position:span.start], position, after_span))
            if span.kind == "verb":  # a kana compound verb, read as the kanji form it spells
                following = next((s for s in spans if s.start >= span.end), None)
                end = following.start if following is not None else len(text)
                morphemes.extend(_kana_verb_tokens(span, text[span.start:end]))
                position, after_span = end, False
                continue
            if span.kind != "aside":
                special[len(morphemes)] = span
                morphemes.append(_morpheme(surface=text[span.start:span.end], key=f"<{span.kind}>", lemma="",
                                          pos1="名詞", pos2=span.kind, pos3="", conj_type="", conj_form="",
                                          reading="", start=span.start, end=span.end))
            position = max(position, span.end)
            after_span = span.kind != "aside"
        if position < len(text):
            morphemes.extend(_tokenize_piece(text[position:], position, after_span))
        self._sentence_text = text
        items, matches = self._items(text, morphemes, special)
        return SentenceCodes(text=text, morphemes=tuple(morphemes), items=tuple(items), matches=tuple(matches))

    # -- matching ----------------------------------------------------------

    def _items(self, text: str, morphemes: list[Morpheme], special: dict[int, _Span]):
        keys = [m.key for m in morphemes]
        surfaces = [m.surface for m in morphemes]
        self._sentence = (morphemes, keys, surfaces, {})  # the vocabulary's matches by start, found once
        self._sentence_has_adverb = "副詞" in {m.pos1 for m in morphemes}
        items: list[Item] = []
        matches: list[CodeMatch] = []
        not_objects = _not_object_words()
        starts = self._starts
        index = 0
        while index < len(morphemes):
            morpheme = morphemes[index]
            if index in special:
                span = special[index]
                item = _item(kind=ItemKind.CODE if span.codes else ItemKind.WORD, first=index, last=index + 1,
                            surface=morpheme.surface, codes=span.codes, via=span.via, noun_like=True)
                items.append(item)
                matches.extend(_code_match(code, index, index + 1, span.via) for code in span.codes)
                index += 1
                continue
            # _may_start_code, its answer per (key, surface) read here first (the same answer)
            may_start = morpheme.pos1 in ("動詞", "副詞") or starts.get((morpheme.key, morpheme.surface))
            if may_start is None:
                may_start = self._may_start_code(morpheme)
            if not may_start and index + 1 < len(morphemes) and morphemes[index + 1].surface in _DRAWN_MARKS:
                may_start = _drawn_out_sound_word(morphemes, index)  # ジュワ|〜|っ|と
            if not may_start and not _thing_noun(morpheme) and morpheme.surface not in self._cookware_heads:
                length, item = 1, self._plain(morphemes, index)  # a particle, a mark: nothing starts here
            else:
                previous_item = items[-1] if items else None
                length, item = self._match(morphemes, keys, surfaces, index, previous_item) if may_start else (0, None)
                if item is None:
                    item = self._noun_item(morphemes, keys, surfaces, index, special)
                    length = item.last - index if item is not None else 1
                if item is None:
                    item = self._plain(morphemes, index)
            if item.kind is ItemKind.CODE and item.codes[0].type in (CodeType.A, CodeType.F) and \
                    item.last < len(morphemes) and morphemes[item.last].surface in not_objects:
                item = dataclasses.replace(item, kind=ItemKind.WORD, codes=())  # 缶汁ごと, 長ねぎ以外: no object
            if item.kind is ItemKind.CODE and item.codes[0].type == CodeType.T and item.last < len(morphemes) and \
                    morphemes[item.last].surface in _NOT_TOOL_AFTER:
                item = dataclasses.replace(item, kind=ItemKind.WORD, codes=())  # はしから (端, the edge): no tool
            elif item.kind is ItemKind.CODE and item.codes[0].type not in (CodeType.S, CodeType.C) and \
                    item.last < len(morphemes) and morphemes[item.last].surface in _absent_words():
                item = dataclasses.replace(item, kind=ItemKind.WORD, codes=())  # ラップなしで: named as not used
            elif item.kind is ItemKind.CODE and item.via not in ("ingredient", "group") and len(item.codes) == 1 and \
                    item.codes[0].type is CodeType.A and self._made_here(item.surface):
                # 黒みつを作る … 黒みつをかける: a sauce or syrup the recipe makes is its intermediate product (F)
                item = dataclasses.replace(item, codes=tuple(dataclasses.replace(c, type=CodeType.F)
                                                             for c in item.codes))
            elif item.kind is ItemKind.CODE and item.codes[0].type in (CodeType.E, CodeType.U, CodeType.T) and \
                    _negated_use(morphemes, item.last, self._sentence_text):
                item = dataclasses.replace(item, kind=ItemKind.WORD, codes=())  # ラップはしないで: not used either
            elif item.kind is ItemKind.CODE and item.last + 1 < len(morphemes) and \
                    morphemes[item.last].surface == "の" and \
                    self._sentence_text.startswith(_measure_words(), morphemes[item.last + 1].start):
                item = dataclasses.replace(item, kind=ItemKind.WORD, codes=())  # 型の高さの半分まで: a level only
            elif item.kind is ItemKind.CODE and item.codes[0].type is CodeType.S and item.last < len(morphemes) and \
                    morphemes[item.last].key == "為る":
                item = dataclasses.replace(item, kind=ItemKind.WORD, codes=())  # 色を均一にする: する's result, no manner
            elif item.kind is ItemKind.CODE and item.codes[0].type is CodeType.S and _compound_adjective_tail(
                    morphemes, item.first, special):
                item = dataclasses.replace(item, kind=ItemKind.WORD, codes=())  # 彩りよく: noun + 良い, no よく
            items.append(item)
            if item.codes:
                matches.extend(_code_match(code, item.first, item.last, item.via) for code in item.codes)
            if item.kind is ItemKind.OPERATION:
                entry = item.entries[0]
                verb = _code(CodeType.V, entry.id, entry.word, item.surface, role=Role.OPERATION,
                            start=morphemes[item.first].start)
                matches.append(_code_match(verb, item.first, item.last, item.via))
            index += length
        items = [self._with_particle(item, morphemes) if item.kind is ItemKind.CODE else item for item in items]
        items = _drop_measure_bases(_attach_references(items))
        return items, matches

    def _may_start_code(self, morpheme: Morpheme) -> bool:
        """Whether :meth:`_match` could find anything at this token: a verb or adverb, a verb stem, or the
        first token of a vocabulary form or of an ingredient name.  False for most particles and marks,
        which then skip the search (the answer is the same, only faster)."""
        if morpheme.pos1 in ("動詞", "副詞"):
            return True
        key, surface = morpheme.key, morpheme.surface
        if morpheme.pos1 == "名詞" and surface.endswith(("ッ", "っ")):
            return True  # グワーッ(と): a sound word read as a noun may be an adverb
        if surface.endswith(_DRAWN_MARKS) or morpheme.pos1 == "記号":
            return True  # さ〜(っと), じゅ(ーっと): the start of a drawn-out sound word
        found = self._starts.get((key, surface))  # the rest depends on key and surface only: once per recipe
        if found is None:
            found = self._starts[key, surface] = surface in self._renyou or \
                len(surface) <= self._longest_name and \
                ((key,) in self._key_prefixes or surface_key(surface) in self._spelling_prefixes) or \
                self.vocabulary.may_start_at(key, surface) or \
                morpheme.pos1 == "名詞" and any(surface[k:] in self._renyou for k in range(1, len(surface) - 1))
        return found

    def _match(self, morphemes, keys, surfaces, start, previous_item=None):
        if start and morphemes[start].pos1 == "動詞" and morphemes[start].pos2 == "非自立可能" and \
                morphemes[start - 1].surface in ("て", "で") and morphemes[start - 1].pos2 == "接続助詞" and \
                morphemes[start].surface in _aux_verbs():
            return 0, None  # 晒しておいた, 入れている: an auxiliary verb, not 置く or 居る
        if start and morphemes[start].pos1 == "動詞" and morphemes[start].pos2 == "非自立可能" and \
                (morphemes[start - 1].pos1 == "動詞" and morphemes[start - 1].conj_form.startswith("連用形") or
                 _is_verb_stem_noun(morphemes[start - 1].surface, morphemes[start - 1].pos1)) and \
                morphemes[start].key in _aspect_tails():
            return 0, None  # 食べきる, 焼きすぎる: the second verb adds aspect, the first is the compound (rule 4)
        candidates = []  # (length, priority, item)
        # The recipe's own ingredients, by keys then by spelling; then short mentions of one (肉 for 鶏もも肉).
        full, partial = self._food_mentions(morphemes, keys, surfaces, start)
        if full is not None:
            size, word = full
            candidates.append((size, 3, self._food_item(word, morphemes, start, size, "ingredient")))
        after_heat = previous_item is not None and previous_item.kind is ItemKind.CODE and \
            previous_item.codes[0].type == CodeType.C
        for length, entries in self._matches_at(morphemes, start):
            entries = reading_fits(_fitting_word_class(entries, morphemes, start, length), morphemes, start, length)
            if not entries:
                continue
            needs_heat = [e for e in entries if "after:C" in e.attribute("when")]
            if needs_heat and len(needs_heat) == len(entries):
                if not after_heat:
                    continue  # 弱火にする / 中火にかける: only right after a heat level
            elif not _content_span(morphemes, start, length) and \
                    not spelled_in_kana(entries, [m.surface for m in morphemes[start:start + length]]):
                continue  # (a kana spelling UniDic split into function words, ちゅう|び: the word; morphology.py)
            item = self._vocab_item(entries, morphemes, start, length)
            if item is not None and self._reading_swallows_particle(item, morphemes, start, length):
                continue  # みずにさらす: 水 + に, not 水煮 read as みずに (the word ends before the particle)
            if item is not None:
                candidates.append((length, 2, item))
                break
        if (self._sentence_has_adverb or morphemes is not self._sentence[0]) and \
                ItemKind.OPERATION not in {c[2].kind for c in candidates}:
            gapped = self._phrase_around_adverb(morphemes, keys, surfaces, start)
            if gapped is not None:
                candidates.append((gapped.last - start, 2, gapped))
        if partial is not None:
            size, word = partial
            candidates.append((size, 1, self._food_item(word, morphemes, start, size, "ingredient")))
        # A verb's 連用形 that UniDic read as a noun or suffix (3分焼き、): the verb itself.
        morpheme = morphemes[start]
        previous = morphemes[start - 1] if start else None
        if morpheme.pos1 != "動詞" and morpheme.surface in self._renyou and _ends_clause(morphemes, start + 1) and \
                (previous is None or not previous.conj_form.startswith("連体形")):
            candidates.append((1, 0, _item(kind=ItemKind.OPERATION, first=start, last=start + 1, surface=morpheme.surface,
                                          entries=self._renyou[morpheme.surface], via="vocab",
                                          conj_form="連用形-一般")))
        # A verbal noun ending the sentence or a clause with する left out (「レンジで1分加熱。」, 「オーブンを予熱、」):
        # the verb it names with する (webstyle7 NOTES 12).
        if morpheme.pos3 == "サ変可能" and morpheme.pos1 == "名詞" and (
                start + 1 == len(morphemes) or morphemes[start + 1].surface in _CLAUSE_END_MARKS) and \
                not any(c[2].kind is ItemKind.OPERATION for c in candidates):
            rows = tuple(e for e in self.vocabulary.lookup_word(morpheme.surface + "する") if e.type == CodeType.V)
            if rows:
                candidates.append((1, 0, _item(kind=ItemKind.OPERATION, first=start, last=start + 1,
                                              surface=morpheme.surface, entries=rows, via="vocab",
                                              conj_form="終止形-一般")))
        # A compound verb the database lacks takes its first verb, else its second (spec 3a rule 4:
        # 割りほぐす -> 割る, 切り落とす -> 切る, すくい取る -> 取る).
        if morpheme.pos1 == "動詞" and not any(c[0] >= 1 and c[2].kind is ItemKind.OPERATION for c in candidates):
            entries = self._compound_entries(morpheme) or homophone_verbs(self.vocabulary, morpheme)  # kana_verbs.py
            if entries:
                candidates.append((1, 0, _item(kind=ItemKind.OPERATION, first=start, last=start + 1, surface=morpheme.surface,
                                              entries=entries, via="compound", conj_form=morpheme.conj_form)))
        # Any cut style written as 〜切りにする (拍子木切りにする): the verb's 連用形 as a suffix, then にする.
        if morpheme.pos1 in ("接尾辞", "名詞") and morpheme.surface in self._renyou and start + 2 < len(morphemes) and \
                morphemes[start + 1].surface == "に" and morphemes[start + 2].key == "為る" and \
                not any(c[0] >= 3 for c in candidates):
            last = morphemes[start + 2]
            candidates.append((3, 0, _item(kind=ItemKind.OPERATION, first=start, last=start + 3,
                                          surface="".join(m.surface for m in morphemes[start:start + 3]),
                                          entries=self._renyou[morpheme.surface], via="vocab", conj_form=last.conj_form)))
        # A compound verb UniDic reads as one noun, then する (こすり洗いする, 水洗いする): one task, its first verb's
        # operation where it has one, else its last part's (spec 3a rule 4).
        if morpheme.pos1 == "名詞" and start + 1 < len(morphemes) and morphemes[start + 1].key == "為る" and \
                morphemes[start + 1].pos1 == "動詞" and not any(c[0] >= 1 and c[2].kind is ItemKind.OPERATION
                                                               for c in candidates):
            entries = self._nominal_compound_entries(morpheme.surface)
            if entries:
                last = morphemes[start + 1]
                candidates.append((2, 0, _item(kind=ItemKind.OPERATION, first=start, last=start + 2,
                                              surface=morpheme.surface + last.surface, entries=entries,
                                              via="compound", conj_form=last.conj_form)))
        # An adverb of manner or degree that UniDic tags as one (ぎゅっと, うっすら): S unless a sequence or
        # quantity word (spec 3a rule 7).
        # The dialect adverb よう (= よく) that UniDic reads as the stem of ようだ after で (キッチンペーパーでよう拭いて):
        # an adverb when a verb follows it directly (ように, ような are followed by their endings).
        if morpheme.pos2 == "助動詞語幹" and morpheme.pos1 == "形状詞" and not candidates and \
                start + 1 < len(morphemes) and morphemes[start + 1].pos1 == "動詞":
            adverb = self._adverb_item(morphemes, start)
            if adverb is not None:
                candidates.append((adverb.last - start, 0, adverb))
        if morpheme.pos1 == "名詞" and not candidates and morpheme.surface.endswith(("ッ", "っ")) and \
                start + 2 < len(morphemes) and morphemes[start + 1].surface == "と" and \
                morphemes[start + 2].pos1 == "動詞":
            # グワーッと混ぜる: a sound word UniDic reads as a noun, with と before a verb, is an adverb of manner
            adverb = self._adverb_item(morphemes, start)
            if adverb is not None:
                candidates.append((adverb.last - start, 0, adverb))
        if not candidates and _drawn_out_sound_word(morphemes, start):
            # ジュワ〜っと, じゅーっと, さ〜っと: a kana word drawn out by marks and closed by っと is a sound word, an
            # adverb of manner whatever UniDic tags its pieces (名詞, 記号, 助詞)
            adverb = self._adverb_item(morphemes, start)
            if adverb is not None:
                candidates.append((adverb.last - start, 0, adverb))
        if morpheme.pos1 == "副詞" and not candidates:
            adverb = self._adverb_item(morphemes, start)
            if adverb is not None:
                candidates.append((adverb.last - start, 0, adverb))
        if not candidates:
            return 0, None
        candidates.sort(key=lambda c: (-c[0], -c[1]))
        size, _, item = candidates[0]
        if item.kind is ItemKind.CODE and item.via == "vocab" and size > 1 and morpheme.pos1 == "助詞" and \
                item.entries and item.surface not in (item.entries[0].word, *item.entries[0].variants) and \
                self._food_mentions(morphemes, keys, surfaces, start + 1)[0] is not None:
            return 0, None  # ボウルにたまご: に + the listed たまご, not 煮卵 read as にたまご

        after = morphemes[start + size] if start + size < len(morphemes) else None
        if item.kind is ItemKind.CODE and item.codes[0].type in (CodeType.A, CodeType.F) and after is not None and \
                after.pos1 == "接尾辞" and after.pos2 in ("形容詞的", "形状詞的"):
            return 0, None  # 粉っぽさ, 油っぽい: a quality, not the food
        if item.kind is ItemKind.CODE and size == 1 and item.codes[0].type in (CodeType.A, CodeType.F) and \
                morpheme.surface in self._renyou and start + 1 < len(morphemes) and \
                morphemes[start + 1].surface == "て" and morphemes[start + 1].pos1 == "助詞":
            # 酒をふりかけて: a food word followed by て is the verb it spells (ふりかけ -> 振りかける).
            return 1, _item(kind=ItemKind.OPERATION, first=start, last=start + 1, surface=morpheme.surface,
                           entries=self._renyou[morpheme.surface], via="vocab", conj_form="連用形-一般")
        # A vocabulary A/F word that names a listed ingredient resolves to it (HM -> ホットケーキミックス).
        if item.kind is ItemKind.CODE and item.via == "vocab" and item.codes[0].type in (CodeType.A, CodeType.F):
            code = item.codes[0]
            word = self._ingredient_by_entry.get((code.type, code.id))
            partial = self._partials.get(tuple(keys[start:start + size])) or \
                self._partial_spellings.get(surface_key("".join(surfaces[start:start + size])))
            resolved = word or partial
            if resolved is not None:
                item = self._food_item(resolved, morphemes, start, size, "ingredient")
        return size, item

    def _noun_item(self, morphemes, keys, surfaces, start, special) -> Item | None:
        """A food part (軸, かさ: the food_parts table) or a run of nouns that nothing matched, classified by
        :func:`infer_noun`: an F (or other noun type) code with id -1 and ``via`` "part" or "inferred"."""
        short = self._short_cookware_item(morphemes, start)
        if short is not None:
            return short
        if not _thing_noun(morphemes[start]):
            return None
        if morphemes[start].surface in _rules().food_parts:
            if start + 1 < len(morphemes) and morphemes[start + 1].pos1 == "名詞" or \
                    start + 2 < len(morphemes) and morphemes[start + 1].surface == "の" and \
                    morphemes[start + 2].pos1 == "名詞" and morphemes[start + 2].surface not in _rules().part_regions:
                return None  # 茎部分の皮, 茎の皮: the part qualifies another noun, which is what the step handles
            if self._sentence_text.startswith(_rules().not_parts, morphemes[start].start):
                return None  # かさが減るまで: the volume, not a mushroom's cap
            end = start + 1
            via = "part"
            code_type = CodeType.F
        else:
            end = start + 1
            while end < len(morphemes) and end not in special and _thing_noun(morphemes[end]) and \
                    morphemes[end].surface not in _rules().food_parts and \
                    (not self._may_start_code(morphemes[end]) or self._match(morphemes, keys, surfaces, end)[1] is None):
                end += 1
            surface = "".join(surfaces[start:end])
            inference = infer_noun(surface, self.vocabulary, self._ingredient_types, default_heads())
            if inference is None or not inference.inferred or inference.reason.startswith("UniDic"):
                return None  # a katakana loanword alone is as often a tool or a mode (ハンドミキサー, 炊飯モード)
            via = "inferred"
            code_type = inference.code_type
        surface = "".join(surfaces[start:end])
        role = Role.TOOL if code_type == CodeType.T else Role.OBJECT
        code = _code(code_type, -1, surface, surface, role=role, start=morphemes[start].start,
                    inferred=via == "inferred")
        return _item(kind=ItemKind.CODE, first=start, last=end, surface=surface, codes=(code,), via=via,
                    noun_like=True)

    def _short_cookware_item(self, morphemes, start) -> Item | None:
        """袋 standing alone in a recipe that names its ポリ袋 (named_cookware_heads): that cookware, coded with its
        type and the word as written.  Not after a number (2袋: a count) or inside a longer noun (黄袋)."""
        morpheme = morphemes[start]
        entry = self._cookware_heads.get(morpheme.surface)
        if entry is None or morpheme.pos1 != "名詞":
            return None
        previous = morphemes[start - 1] if start else None
        following = morphemes[start + 1] if start + 1 < len(morphemes) else None
        if previous is not None and previous.pos1 in ("名詞", "接頭辞") or \
                following is not None and following.pos1 in ("名詞", "接尾辞"):
            return None
        role = Role.TOOL if entry.type == CodeType.T else Role.OBJECT
        code = _code(entry.type, entry.id, entry.word, morpheme.surface, role=role, start=morpheme.start)
        return _item(kind=ItemKind.CODE, first=start, last=start + 1, surface=morpheme.surface, codes=(code,),
                     entries=(entry,), via="vocab", noun_like=True)

    def _compound_entries(self, morpheme: Morpheme) -> tuple[VocabEntry, ...]:
        """V rows of a compound verb written as one token: its first verb's where it has one, else its second's."""
        surface = morpheme.surface
        if morpheme.key in _own_compounds():
            return ()  # 繰り返す (repeat): a word of its own, not 返す (vocab/phrases/own_compounds.tsv)
        if morpheme.key in _intransitive_verbs():
            return ()  # 焼き上がる: an intransitive (rule 14), a task only in a temporal clause, not 焼く's transitive act
        for split in range(2, len(surface)):
            first, second = surface[:split], surface[split:]
            if first[-1] not in _RENYOU_ENDINGS:
                continue  # not a verb's 連用形 (煮 + 詰める is no split: one kana at least)
            first_rows = self._renyou.get(first) or self._rows_of_renyou(first)
            if first_rows and _lemma_begins_with_verb(morpheme.lemma, first, first_rows):
                return first_rows
            rest = tokenize_word(second)
            if len(rest) != 1 or rest[0].pos1 != "動詞":
                continue
            second_rows = tuple(e for e in self.vocabulary.lookup_word(rest[0].key) if e.type == CodeType.V)
            if second_rows:
                return second_rows
        return ()

    def _nominal_compound_entries(self, surface: str) -> tuple[VocabEntry, ...]:
        """V rows of a noun that ends in a listed verb's 連用形 of 2+ characters after a prefix (こすり|洗い,
        水|洗い): the prefix's rows where it is a verb's 連用形 with some (rule 4), else the last part's."""
        for split in range(1, len(surface) - 1):
            prefix, last = surface[:split], surface[split:]
            rows = self._renyou.get(last)
            if not rows:
                continue
            first_rows = self._renyou.get(prefix) or (self._rows_of_renyou(prefix)
                                                      if prefix[-1] in _RENYOU_ENDINGS else ())
            return first_rows or rows
        return ()

    def _rows_of_renyou(self, stem: str) -> tuple[VocabEntry, ...]:
        """V rows of the verb whose 連用形 is ``stem`` (割り -> 割る, 混ぜ -> 混ぜる), by dictionary form."""
        forms = [stem + "る"]
        if stem[-1] in _GODAN_FROM_RENYOU:
            forms.append(stem[:-1] + _GODAN_FROM_RENYOU[stem[-1]])
        for form in forms:
            rows = tuple(e for e in self.vocabulary.lookup_word(form) if e.type == CodeType.V)
            if rows:
                return rows
        return ()

    def _reading_swallows_particle(self, item: Item, morphemes, start: int, size: int) -> bool:
        """Whether a code matched only by a kana reading ends in a particle while the tokens before it are a word
        of their own (みず|に: 水 and に, not 水煮): the reading is a coincidence of spelling."""
        if item.kind is not ItemKind.CODE or size < 2 or morphemes[start + size - 1].pos1 != "助詞" or \
                not item.entries or item.surface in (item.entries[0].word, *item.entries[0].variants):
            return False
        return any(length == size - 1 for length, _ in self._matches_at(morphemes, start))

    def _phrase_around_adverb(self, morphemes, keys, surfaces, start) -> Item | None:
        """A multi-word operation of the V table with an adverb written inside it (火をやや弱める, 火を少し強める: 火を
        弱める with やや): the operation over the whole run, the adverb its S code (spec 3a rule 7), or None."""
        if morphemes[start].pos1 in ("助詞", "助動詞", "補助記号", "副詞"):
            return None
        # the object's tokens (one noun, or the kana UniDic splits: み|ず|け), its particle, then the adverb
        adverb = next((k for k in range(start + 2, min(start + 5, len(morphemes)))
                       if morphemes[k].pos1 == "副詞" and morphemes[k - 1].pos1 == "助詞"), None)
        if adverb is None or adverb + 1 >= len(morphemes) or \
                any(m.pos1 in ("助詞", "補助記号") for m in morphemes[start:adverb - 1]):
            return None
        modifier = self._adverb_item(morphemes, adverb)  # (ぐっ + と is one adverb)
        after = modifier.last if modifier is not None else adverb + 1
        without = [*keys[:adverb], *keys[after:]], [*surfaces[:adverb], *surfaces[after:]]
        for length, entries in self.vocabulary.matches_at(*without, start):
            verbs = tuple(e for e in entries if e.type == CodeType.V)
            if length < 3 or not verbs:
                continue
            last = start + length + after - adverb
            codes = self._embedded_codes(morphemes, start, last - start)  # ラップをふんわりかける: U:ラップ, S:ふんわり
            if modifier is not None and not any(c.start == modifier.codes[0].start for c in codes):
                codes = tuple(sorted((*codes, *modifier.codes), key=lambda c: c.start))
            return _item(kind=ItemKind.OPERATION, first=start, last=last,
                         surface="".join(m.surface for m in morphemes[start:last]), entries=verbs, via="vocab",
                         codes=codes, conj_form=morphemes[last - 1].conj_form)
        return None

    def _adverb_item(self, morphemes, start) -> Item | None:
        """An inferred S code for an adverb no table lists (id -1); ぎゅっ + と is one word, and so are a sound word
        said twice (ざっくざっく) and one drawn out by marks UniDic splits off (じゅわ + 〜 + っ + と)."""
        morpheme = morphemes[start]
        end = start + 1
        if end < len(morphemes) and morphemes[end].surface == morpheme.surface and morphemes[end].pos1 == "副詞":
            end += 1  # ざっくざっく
        while end < len(morphemes) and morphemes[end].pos1 == "補助記号" and morphemes[end].surface in _DRAWN_OUT:
            end += 1  # じゅわ〜っ, ふわーっ
        if morphemes[end - 1].surface.endswith(("っ", "ッ", "ー")) and end < len(morphemes) and \
                morphemes[end].surface == "と":
            end += 1
        elif end < len(morphemes) and morphemes[end].surface in ("っと", "ッと") and morphemes[end].pos1 == "助詞":
            end += 1  # ぎゅっぎゅ|っと: UniDic reads the sound word's closing っと as the particle と
        size = end - start
        surface = "".join(m.surface for m in morphemes[start:start + size])
        if morpheme.surface in _rules().not_s_adverbs or surface in _rules().not_s_adverbs:
            return None
        code = _code(CodeType.S, -1, surface, surface, role=Role.MODIFIER, start=morpheme.start)
        return _item(kind=ItemKind.CODE, first=start, last=start + size, surface=surface, codes=(code,), via="adverb")

    def _food_item(self, word: RecipeWord, morphemes, start, size, via) -> Item:
        surface = "".join(m.surface for m in morphemes[start:start + size])
        code = _code(word.code_type, word.vocab_id, word.name, surface, start=morphemes[start].start)
        return _item(kind=ItemKind.CODE, first=start, last=start + size, surface=surface, codes=(code,), via=via,
                    noun_like=True)

    def _vocab_item(self, entries: tuple[VocabEntry, ...], morphemes, start, size) -> Item | None:
        surface = "".join(m.surface for m in morphemes[start:start + size])
        verbs = tuple(e for e in entries if e.type == CodeType.V)
        others = [e for e in entries if e.type != CodeType.V and
                  not (e.type == CodeType.S and not self.vocabulary.spelled(e, surface))]
        if others and size == 1 and _merged_loanword(morphemes[start]):
            # ガラス (glass, the material) and グラス (a glass) are one UniDic lemma: a loanword names a row
            # only as that row spells it
            others = [e for e in others if self.vocabulary.spelled(e, surface)]
        if others and others[0].type in (CodeType.E, CodeType.U, CodeType.T) and \
                _activity_compound(morphemes, start, size):
            others = []
        if not others and not verbs:
            return None
        if others:
            entry = others[0]
            if entry.type == CodeType.C and _attributive_form(entry, surface) and \
                    (not _noun_follows(morphemes, start + size) or not surface.endswith(("た", "だ", "の")) or
                     not self._cookware_at(morphemes, start + size)):
                if verbs:
                    return _item(kind=ItemKind.OPERATION, first=start, last=start + size, surface=surface, entries=verbs, via="vocab")
                return None  # 熱したら: the verb 熱する, matched on its own
            word = entry.attribute("heat") if entry.type == CodeType.C else entry.word
            role = {CodeType.C: Role.HEAT, CodeType.S: Role.MODIFIER}.get(entry.type, Role.OBJECT)
            code = _code(entry.type, entry.id, word, surface, role=role, start=morphemes[start].start)
            last = morphemes[start + size - 1]
            return _item(kind=ItemKind.CODE, first=start, last=start + size, surface=surface, codes=(code,), entries=(entry,),
                        via="vocab", noun_like=last.pos1 in ("名詞", "接尾辞") or entry.type in
                        (CodeType.E, CodeType.U, CodeType.T, CodeType.A, CodeType.F))
        if verbs:
            return _item(kind=ItemKind.OPERATION, first=start, last=start + size, surface=surface, entries=verbs, via="vocab",
                        noun_like=morphemes[start + size - 1].pos1 in ("名詞", "接尾辞"),
                        codes=self._embedded_codes(morphemes, start, size,
                                                   any(v.attribute("operation") == "sprinkle" for v in verbs)),
                        conj_form=morphemes[start + size - 1].conj_form)
        return None

    def _matches_at(self, morphemes, start) -> list[tuple[int, tuple[VocabEntry, ...]]]:
        """``Vocabulary.matches_at`` over the sentence's tokens, each start looked up once a sentence."""
        sentence_morphemes, keys, surfaces, found = self._sentence
        if morphemes is not sentence_morphemes:
            return self.vocabulary.matches_at([m.key for m in morphemes], [m.surface for m in morphemes], start)
        matches = found.get(start)
        if matches is None:
            matches = found[start] = self.vocabulary.matches_at(keys, surfaces, start)
        return matches

    def _cookware_at(self, morphemes, start) -> bool:
        """Whether an E or U word starts at ``start`` (熱した|フライパン), not a food (温めた|牛乳): rule 5."""
        for _, entries in self._matches_at(morphemes, start):
            if any(e.type in (CodeType.E, CodeType.U) for e in entries):
                return True
        return False

    def _embedded_codes(self, morphemes, start, size, sprinkles: bool = False) -> tuple[Code, ...]:
        """Cookware, tools and S adverbs written inside a multi-word operation (包丁を入れる -> T:包丁, ラップをふんわりと
        する -> S:ふんわり); with ``sprinkles`` (a sprinkle row), also the seasoning or flour it names, its
        object (塩こしょうする -> A:塩こしょう, as 塩こしょうをふる; 打ち粉をする -> F:打ち粉); a seasoning inside
        another verb (塩ゆでする) stays uncoded."""
        if size < 2:
            return ()
        keys = [m.key for m in morphemes[start:start + size]]
        surfaces = [m.surface for m in morphemes[start:start + size]]
        types = (CodeType.E, CodeType.U, CodeType.T, CodeType.S, CodeType.A, CodeType.F) if sprinkles else \
            (CodeType.E, CodeType.U, CodeType.T, CodeType.S)
        codes = []
        covered = 0  # (the tokens of an embedded seasoning already coded: 塩|こしょう is one A:塩こしょう)
        for offset in range(size - 1):
            for length, entries in self.vocabulary.matches_at(keys, surfaces, offset):
                if length >= size or offset < covered:
                    continue
                entry = next((e for e in entries if e.type in types), None)
                if entry is not None:  # (an S adverb inside: ラップをふんわりとする)
                    text = "".join(surfaces[offset:offset + length])
                    role = {CodeType.T: Role.TOOL, CodeType.S: Role.MODIFIER, CodeType.A: Role.OBJECT,
                            CodeType.F: Role.OBJECT}.get(entry.type, Role.TARGET)
                    codes.append(_code(entry.type, entry.id, entry.word, text, role=role,
                                      start=morphemes[start + offset].start))
                    if entry.type in (CodeType.A, CodeType.F):
                        covered = offset + length
                break
        return tuple(codes)

    def _plain(self, morphemes, index) -> Item:
        morpheme = morphemes[index]
        if morpheme.pos1 == "動詞" and morpheme.surface in _rules().sequence_verbs and index + 1 < len(morphemes) and \
                morphemes[index + 1].surface in ("て", "で"):
            return _item(kind=ItemKind.WORD, first=index, last=index + 1, surface=morpheme.surface)  # 続いて, 改めて
        if morpheme.pos1 == "動詞" and morpheme.pos2 != "非自立可能" or \
                (morpheme.pos1 == "動詞" and morpheme.key in ("為る", "成る") and _is_main_suru(morphemes, index)):
            kind = ItemKind.VERB
        elif morpheme.pos1 == "動詞":
            kind = ItemKind.AUXILIARY if _after_te_or_verb(morphemes, index) else ItemKind.VERB
        elif morpheme.pos1 in ("助詞",):
            kind = ItemKind.PARTICLE
        elif morpheme.pos1 in ("補助記号", "空白"):
            kind = ItemKind.PUNCTUATION
        elif morpheme.pos1 == "助動詞":
            kind = ItemKind.AUXILIARY
        else:
            kind = ItemKind.WORD
        return _item(kind=kind, first=index, last=index + 1, surface=morpheme.surface,
                    noun_like=morpheme.pos1 in ("名詞", "代名詞", "接尾辞") and morpheme.pos2 != "数詞",
                    conj_form=morpheme.conj_form)

    def _with_particle(self, item: Item, morphemes) -> Item:
        if item.kind is not ItemKind.CODE:
            return item
        particle = ""
        index = item.last
        if index < len(morphemes) and morphemes[index].surface in ("の",) and index + 1 < len(morphemes) and \
                morphemes[index + 1].surface in _rules().places_on_food:
            index += 2  # 豆腐の上に: a destination
        if index < len(morphemes) and (morphemes[index].pos1 == "助詞" or morphemes[index].surface in ("、", ",", "・")):
            particle = morphemes[index].surface
            if particle == "に" and index + 1 < len(morphemes) and morphemes[index + 1].surface in ("は",):
                particle = "に"
        role_by_particle = {"を": Role.OBJECT, "に": Role.TARGET, "へ": Role.TARGET, "で": Role.TOOL}
        codes = []
        for code in item.codes:
            role = code.role
            if code.type in (CodeType.C,):
                role = Role.HEAT
            elif code.type == CodeType.S:
                role = Role.MODIFIER
            elif particle in role_by_particle:
                role = role_by_particle[particle]
                if role == Role.TOOL and code.type in (CodeType.E, CodeType.U):
                    role = Role.PLACE
                if role == Role.TOOL and code.type in (CodeType.A, CodeType.F):
                    role = Role.OBJECT
                if role == Role.TARGET and code.type in (CodeType.A, CodeType.F):
                    role = Role.TARGET
            elif code.type in (CodeType.E, CodeType.U):
                role = Role.TARGET
            elif code.type == CodeType.T:
                role = Role.TOOL
            codes.append(code if role == code.role else _with_role(code, role))
        codes = tuple(codes)
        if particle == item.particle and codes == item.codes:
            return item
        return _with_codes(item, codes, particle)


# Every code item of every sentence passes through _with_particle: its copies are built field by field, which
# costs a third of dataclasses.replace.  Both list every field of Code and Item (tests/test_stage_tables.py
# checks that they keep every other field).

def _with_role(code: Code, role: Role) -> Code:
    """``dataclasses.replace(code, role=role)``."""
    return _code(code.type, code.id, code.word, code.surface, role, code.ref, code.start, code.inferred)


def _with_codes(item: Item, codes: tuple[Code, ...], particle: str) -> Item:
    """``dataclasses.replace(item, codes=codes, particle=particle)``."""
    return _item(item.kind, item.first, item.last, item.surface, codes, item.entries, particle, item.via,
                item.noun_like, item.conj_form)


_NOUN_CONTEXT = "肉"
_CONTENT_WORDS = ("動詞", "名詞", "形容詞", "副詞", "形状詞", "接頭辞", "代名詞")  # what a phrase begins with
_ABOUT = "程"  # after a quantity: about (十分程, 3分程), as ほど
#: A tool is what an act is done with (で, を使って); a word of a tool's spelling followed by these names a place
#: (はしから巻く: from the edge, 端, not 箸).
_NOT_TOOL_AFTER = ("から", "より")
_PHRASE_SPACE = re.compile("[ \u3000]")
_PHRASE = re.compile("[^ \u3000]+")  # a phrase of a text written with spaces between phrases


def _kana_verb_tokens(span: _Span, written: str) -> list[Morpheme]:
    """The tokens of a kana compound verb and the text after it up to the next span (まわしいれて、…): read with
    the verb in its kanji form (回し入れて、…), so that its ending (て, よう, ます) is read as the verb's; each token
    keeps the text's surface and offsets."""
    stem = written[:span.end - span.start]
    tokens = tokenize(span.via + written[len(stem):])
    if not tokens or not tokens[0].surface.startswith(span.via) or tokens[0].pos1 != "動詞":
        return [_as_written(tokenize_word(span.via)[0], stem, span.start)]
    shift = len(stem) - len(span.via)  # the kana spelling is longer than the kanji form (まわし: 回し)
    verb_end = len(tokens[0].surface) + shift
    result = [_as_written(tokens[0], written[:verb_end], span.start)]
    result.extend(dataclasses.replace(token, start=token.start + shift + span.start,
                                      end=token.end + shift + span.start) for token in tokens[1:])
    return result


def _as_written(token: Morpheme, surface: str, start: int) -> Morpheme:
    """``token`` (UniDic's reading of a kanji spelling) as the text wrote it: its surface and offsets."""
    return dataclasses.replace(token, surface=surface, start=start, end=start + len(surface))


def _tokenize_piece(piece: str, offset: int, after_noun: bool, context: str = "") -> list[Morpheme]:
    """Tokenise the text between special spans.  After a noun-like span (a reference, a group, a
    number, an ingredient) the piece is read behind a neutral noun, so that はいちょう切り is
    は + いちょう切り and not はい + ...

    A space starts a phrase (children's recipes write なべに あぶらを いれて): a phrase that UniDic, reading the
    text around it, begins with a particle or an auxiliary is read again on its own, so that its first kana
    start a word (12ふん やきます is 焼きます, not や + 来ます; 30ぷん やすませます is 休ませます, not や + 済ませます)."""
    if after_noun and piece.startswith(_ABOUT) and len(piece) > len(_ABOUT):
        # 3分程よく炒める: 程 after a number is "about" (ほど), then the adverb よく, not 程よく (moderately)
        return list(tokenize(_ABOUT, offset)) + _tokenize_piece(piece[len(_ABOUT):], offset + len(_ABOUT), False)
    morphemes = _tokenize_in_context(piece, offset, context or (_NOUN_CONTEXT if after_noun else ""))
    if not _PHRASE_SPACE.search(piece):
        return morphemes
    for phrase in _PHRASE.finditer(piece):
        start, end = offset + phrase.start(), offset + phrase.end()
        position = next((k for k, m in enumerate(morphemes) if m.start >= start), None)
        if phrase.start() == 0 or position is None or morphemes[position].start != start or \
                not _leans_on_word_before(morphemes[position], morphemes[position - 1] if position else None):
            continue
        alone = tokenize(phrase.group(0), start)
        if alone and alone[0].pos1 in _CONTENT_WORDS and \
                not _leans_on_word_before(alone[0], morphemes[position - 1] if position else None):
            morphemes = [m for m in morphemes if m.end <= start] + list(alone) + \
                [m for m in morphemes if m.start >= end]
    return morphemes


def _leans_on_word_before(morpheme: Morpheme, before: Morpheme | None) -> bool:
    """Whether a token can only follow a word: a particle, an auxiliary, or, after a て-form, a verb UniDic read
    as its auxiliary (わけて いれ read as 分けている's いる; ふたを して stays する)."""
    return morpheme.pos1 in ("助詞", "助動詞") or morpheme.pos1 == "動詞" and morpheme.pos2 == "非自立可能" and \
        before is not None and before.surface in ("て", "で") and before.pos1 == "助詞"


def _tokenize_in_context(piece: str, offset: int, context: str) -> list[Morpheme]:
    """The piece's tokens, read behind ``context``: a neutral noun after a noun-like span, the kanji form of a
    kana compound verb after one (まわしいれ|て: the て of 回し入れて), or nothing (:func:`_tokenize_piece`)."""
    if context:
        primed = tokenize(context + piece, offset - len(context))
        if primed and primed[0].surface == context:
            return list(primed[1:])
    return list(tokenize(piece, offset))


@functools.lru_cache(maxsize=4096)
def _is_verb_stem_noun(surface: str, pos1: str) -> bool:
    """Whether a noun token is a verb's 連用形 that UniDic read as its noun (色の変わり|かけた: 変わる), so that the
    verb after it is the second verb of a compound."""
    if pos1 != "名詞" or len(surface) < 2 or surface[-1] not in _RENYOU_ENDINGS:
        return False
    forms = [surface + "る"]
    if surface[-1] in _GODAN_FROM_RENYOU:
        forms.append(surface[:-1] + _GODAN_FROM_RENYOU[surface[-1]])
    return any(len(tokens) == 1 and tokens[0].pos1 == "動詞" for tokens in map(tokenize_word, forms))


@functools.lru_cache(maxsize=8)
def _renyou_index(vocabulary: Vocabulary) -> dict[str, tuple[VocabEntry, ...]]:
    """連用形 stem -> the V rows of its verb; kept in the index cache (it tokenises every V form)."""
    digest = stamped_digest("renyou", [Path(__file__)], vocabulary.digest,
                            lambda: content_digest(vocabulary.digest, Path(__file__).read_bytes())
                            ) if vocabulary.digest else None
    return cached_derivation("renyou", digest, lambda: _build_renyou_index(vocabulary))


def _lemma_begins_with_verb(lemma: str, stem: str, rows: tuple[VocabEntry, ...]) -> bool:
    """Whether a one-token compound's UniDic lemma starts with the verb ``stem`` spells (割り解す: 割り), so that
    a word merely spelled like one (こしらえる, lemma 拵える, is not 漉し + らえる) is not taken for it."""
    if not lemma or lemma.startswith(stem):
        return True
    return any(lemma.startswith(renyou) for row in rows for form in (row.word, *row.variants)
               if (renyou := _renyoukei(form)))


def _build_renyou_index(vocabulary: Vocabulary) -> dict[str, tuple[VocabEntry, ...]]:
    index: dict[str, list[VocabEntry]] = {}
    for entry in vocabulary.entries(CodeType.V):
        head = _renyoukei(entry.word)
        for form in (entry.word, *entry.variants):
            stem = _renyoukei(form)
            if stem is None and head is not None and form[-1] == entry.word[-1]:
                stem = form[:-1] + head[-1] if head[:-1] == entry.word[:-1] else None
            if stem and len(stem) >= 2:
                index.setdefault(stem, []).append(entry)
    return {k: tuple(v) for k, v in index.items()}


_THING_NOUNS = ("普通名詞", "固有名詞")
_CLAUSE_END_MARKS = frozenset("。、，,！!？?")  # what may follow a verbal noun that ends a clause with する left out


def _thing_noun(morpheme: Morpheme) -> bool:
    """A common or proper noun that can name a thing: not サ変可能 (炒め), 副詞可能 (後), 助数詞可能 (枚)."""
    return morpheme.pos1 == "名詞" and morpheme.pos2 in _THING_NOUNS and morpheme.pos3 not in NOT_THINGS


_FUNCTION_POS = ("助詞", "助動詞", "補助記号", "空白")
#: Auxiliaries a verb form may end on, in any conjugation: the causative and passive (なじま|せ|ます,
#: しんなりさ|せ|て, 混ぜ|られ|て are the verbs なじませる, させる, 混ぜられる).
_VERB_FORMING_AUXILIARIES = ("せる", "させる", "れる", "られる")


_THING_TYPES = (CodeType.A, CodeType.F, CodeType.E, CodeType.U, CodeType.T)


def _fitting_word_class(entries: tuple[VocabEntry, ...], morphemes, start, size) -> tuple[VocabEntry, ...]:
    """The rows a span may be: one verb token (出し of 冷蔵庫から出して, lemma 出す) names no thing, though a
    noun row spells a form the same (だし's 出し); the rows of things are left out for it."""
    if size == 1 and morphemes[start].pos1 == "動詞":
        if morphemes[start].surface.startswith(_rules().intransitive_forms):
            return ()  # 割れた豆: the intransitive 割れる (broken), which UniDic gives 割る's lemma; no crack
        return tuple(e for e in entries if e.type not in _THING_TYPES)
    return entries


def _activity_compound(morphemes, start, size) -> bool:
    """キャッチボール(を)する: a katakana cookware or tool word that ends a katakana compound noun done with する names
    the activity, not the thing (ボール is no ボウル there; ラップをする, with no noun before, stays the sheet)."""
    after = start + size
    if start == 0 or after >= len(morphemes):
        return False
    before = morphemes[start - 1]
    if before.pos1 != "名詞" or not _is_katakana(before.surface) or \
            not all(_is_katakana(m.surface) for m in morphemes[start:after]):
        return False
    if morphemes[after].surface == "を" and morphemes[after].pos1 == "助詞":
        after += 1
    return after < len(morphemes) and morphemes[after].key == "為る"


def _is_katakana(text: str) -> bool:
    return bool(text) and all("\u30a0" <= ch <= "\u30ff" for ch in text)


def _merged_loanword(morpheme: Morpheme) -> bool:
    """A katakana loanword token (its UniDic lemma glossed: ガラス-glass): UniDic files loanwords of one origin under
    one lemma (グラス, a glass, under ガラス, the material), so the lemma alone may name another thing."""
    return "-" in morpheme.lemma and _is_katakana(morpheme.surface)


def _compound_adjective_tail(morphemes, first, special) -> bool:
    """彩りよく, 色よく, バランスよく: an adjective written right after a common noun, with no particle between,
    is the second half of a compound adjective (noun + 良い: colourfully, evenly), not the S adverb it spells
    (spec 3a rule 7 codes よく, 軽く as manner or degree of the act).  A noun UniDic marks as adverbial (副詞可能:
    まま, うち) ends its own phrase: 袋のまま軽くもむ codes 軽く."""
    if first == 0 or morphemes[first].pos1 != "形容詞" or (first - 1) in special:
        return False
    before = morphemes[first - 1]
    return before.pos1 == "名詞" and before.pos2 == "普通名詞" and before.pos3 != "副詞可能"


def _content_span(morphemes, start, size) -> bool:
    """A code starts and ends on content words: never on a particle or auxiliary (です is not 酢), except
    た, に, ず (絶えず, an adverb of a verb and its negative) and the causative or passive auxiliary, whose
    conjugated stems (せ, させ, れ, られ) end verb forms."""
    first, last = morphemes[start], morphemes[start + size - 1]
    if first.pos1 in _FUNCTION_POS:
        return False
    if last.pos1 in ("助動詞", "補助記号") and size > 1 and last.surface not in ("た", "に", "ず") and \
            not (last.pos1 == "助動詞" and last.key in _VERB_FORMING_AUXILIARIES):
        return False
    return True


def _ends_clause(morphemes, index) -> bool:
    if index >= len(morphemes):
        return True
    nxt = morphemes[index]
    return nxt.surface in ("、", ",", "。", "!", "?", "て", "・") or nxt.pos1 == "補助記号"


def _noun_follows(morphemes, index) -> bool:
    if index >= len(morphemes):
        return False
    nxt = morphemes[index]
    return nxt.pos1 in ("名詞", "接頭辞", "代名詞") or nxt.pos2 in ("ref", "group", "number")


def _attributive_form(entry: VocabEntry, surface: str) -> bool:
    """A C form built on a verb (熱した, 温めた): it qualifies a noun only when written attributively."""
    verb_based = any(form.endswith(("た", "だ", "ている", "て", "の")) for form in (entry.word, *entry.variants))
    return verb_based


def _is_main_suru(morphemes, index) -> bool:
    """する/なる as a main verb (乾煎りをする, 柔らかくなる), not an auxiliary after て."""
    return not _after_te_or_verb(morphemes, index)


def _after_te_or_verb(morphemes, index) -> bool:
    if index == 0:
        return False
    previous = morphemes[index - 1]
    return previous.surface in ("て", "で") and previous.pos2 == "接続助詞" and \
        morphemes[index].surface in _aux_verbs() or previous.pos1 == "動詞"


def _drop_measure_bases(items: list[Item]) -> list[Item]:
    """湯の1%の塩, 米の1.2倍の水: a food before の, a number and の another food is the basis of that food's
    measure, not a thing the step acts on (spec section 1: quantities are no codes): its code is dropped."""
    result = list(items)
    for k, item in enumerate(items):
        if not (item.kind is ItemKind.CODE and item.particle == "の" and
                all(c.type in (CodeType.A, CodeType.F) and c.ref is None for c in item.codes)):
            continue
        j = k + 1
        while j < len(items) and items[j].kind is ItemKind.PARTICLE and items[j].surface == "の":
            j += 1
        if j >= len(items) or items[j].kind is not ItemKind.WORD or not items[j].surface[:1].isdigit():
            continue
        while j < len(items) and items[j].kind in (ItemKind.WORD, ItemKind.PUNCTUATION) and items[j].surface not in "、。":
            j += 1
        if j + 1 < len(items) and items[j].kind is ItemKind.PARTICLE and items[j].surface == "の" and \
                items[j + 1].kind is ItemKind.CODE and all(c.type in (CodeType.A, CodeType.F) for c in items[j + 1].codes):
            result[k] = dataclasses.replace(item, kind=ItemKind.WORD, codes=())
    return result


_LIST_MARKS = ("、", "と", "・", ",")


def _continues_a_referenced_list(done: list[Item]) -> bool:
    """The items before a reference end in a food named with another reference and a list mark (「1の玉ねぎ、」)."""
    for item in reversed(done):
        if item.kind in (ItemKind.PARTICLE, ItemKind.PUNCTUATION) and item.surface in _LIST_MARKS:
            continue
        return item.kind is ItemKind.CODE and item.particle in _LIST_MARKS and \
            any(c.ref is not None and not c.word.startswith("@") for c in item.codes)
    return False


def _attach_references(items: list[Item]) -> list[Item]:
    """Spec 3a rule 10: 「②のキャベツ、にんじん」 is F:@2|キャベツ and F:@2|にんじん, one code each;
    「（１）のボウル」 keeps the container's code and F:@1. A reference inside a list that another reference opened
    (「1の玉ねぎ、2のパン粉、卵」) names its own food only: the foods after it are the list's plain members (webstyle9
    dev e04, webstyle10 dev k03)."""
    result: list[Item] = []
    index = 0
    while index < len(items):
        item = items[index]
        is_ref = item.kind is ItemKind.CODE and len(item.codes) == 1 and item.codes[0].ref is not None and \
            item.codes[0].word.startswith("@") and item.particle == "の"
        if not is_ref:
            result.append(item)
            index += 1
            continue
        ref = item.codes[0].ref
        follower = index + 1
        while follower < len(items) and items[follower].kind is ItemKind.PARTICLE and items[follower].surface == "の":
            follower += 1
        foods = []
        scan = follower
        while scan < len(items) and items[scan].kind is ItemKind.CODE and \
                all(c.type in (CodeType.A, CodeType.F) and c.ref is None for c in items[scan].codes):
            foods.append(scan)
            if items[scan].particle not in _LIST_MARKS or _continues_a_referenced_list(result):
                break
            scan += 1
            while scan < len(items) and items[scan].kind in (ItemKind.PARTICLE, ItemKind.PUNCTUATION) and \
                    items[scan].surface in _LIST_MARKS:
                scan += 1
        if not foods:
            result.append(item)  # a container or nothing after it: the reference stays a code of its own
            index += 1
            continue
        # the reference and its の are absorbed into the foods (切った2の豚肉: the relative clause's head is the food)
        for position in range(follower, foods[-1] + 1):
            other = items[position]
            if position == follower and other.via == "group" and len(other.codes) > 1:
                # 2の生地: the group was made in step 2; its product is one code, F:@2|生地
                first = other.codes[0]
                codes = (_code(CodeType.F, -1, other.surface, other.surface, role=first.role, ref=ref,
                              start=first.start),)
                other = dataclasses.replace(other, codes=codes)
            elif position in foods:
                # a food named with a reference is that step's intermediate product: an F code even where the
                # word alone is an A (「1のだし汁」 is F:@1|だし汁)
                codes = tuple(dataclasses.replace(c, ref=ref, type=CodeType.F) for c in other.codes)
                other = dataclasses.replace(other, codes=codes)
            result.append(other)
        index = foods[-1] + 1
    return result


@functools.lru_cache(maxsize=1)
def _aux_verbs() -> frozenset[str]:
    from kitchen_planner.analysis.phrases import default_phrases
    return frozenset(default_phrases()["auxiliary_verbs"].patterns())
