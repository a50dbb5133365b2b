"""The analysis pipeline: recipe -> morphemes -> codes -> tasks (the paper's Fig. 1, upper half).

Only this module chains the stages; each stage knows nothing of the others'
internals.
"""

from __future__ import annotations

import dataclasses
import functools
import re
import time
from pathlib import Path

from kitchen_planner.analysis.collector import collector_paused
from kitchen_planner.analysis.exclusions import opens_a_note, refine_exclusion, refine_in_context
from kitchen_planner.analysis.extraction import Extractor
from kitchen_planner.analysis.fastvalues import builder
from kitchen_planner.analysis.morphology import tokenize
from kitchen_planner.analysis.phrases import default_phrases
from kitchen_planner.analysis.reader import parse_recipe_text, read_recipe
from kitchen_planner.analysis.sequencing import Sequencer, decide_exclusion, restates_foods, timed_rest
from kitchen_planner.analysis.textnorm import fold_width, split_sentences
from kitchen_planner.analysis.variants import normalise_recipe
from kitchen_planner.types import CodeMatch, CodeType, Exclusion, Recipe, RecipeAnalysis, SentenceAnalysis, StepAnalysis
from kitchen_planner.analysis.vocabulary import Vocabulary, load_vocabulary

# Each sentence's values, built as their dataclasses' __init__ would, at a third of the cost (fastvalues.py).
_code_match, _sentence_analysis = builder(CodeMatch), builder(SentenceAnalysis)

_TITLE_MAX_CHARS = 20  # a step heading is short


@functools.lru_cache(maxsize=4)
def _cached_vocabulary(directory: str | None) -> Vocabulary:
    return load_vocabulary(directory)


@functools.lru_cache(maxsize=4)
def _sequencer(vocabulary: Vocabulary) -> Sequencer:
    return Sequencer(vocabulary)


def load_default_vocabulary() -> Vocabulary:
    """The bundled motion code database (loaded once per process)."""
    return _cached_vocabulary(None)


# Operations done while another goes on (アクが出たらすくう while it simmers): a sentence of only these leaves the
# operation instructed last as it was, so 「…煮る。」「アクをすくう。」「煮えたら…」 is one simmer (rule 13).
_DURING_ANOTHER = ("skim",)


@collector_paused
def analyze_recipe(recipe: Recipe, vocabulary: Vocabulary | None = None) -> RecipeAnalysis:
    """Analyse a parsed recipe into tasks, step by step and sentence by sentence."""
    started = time.perf_counter()
    vocabulary = vocabulary or load_default_vocabulary()
    recipe = normalise_recipe(recipe)  # furigana, old kanji, kanji numerals, broken lines (analysis/variants.py)
    extractor = _RespellingExtractor(Extractor(vocabulary, recipe))
    sequencer = _sequencer(vocabulary)
    steps = []
    last_operation = ""  # the operation instructed last, across sentences and steps (spec 3a rule 13)
    last_codes: tuple = ()  # its codes, and the foods of every task before (a relative clause restating it)
    seen_foods: list = []
    for step in recipe.steps:
        sentences = []
        instructed_in_step = False  # a relative clause restates only within its step (a new step's 巻いた卵 is a product)
        analysed, results, heading = split_heading(split_sentences(step.text), extractor, sequencer)
        quoted = _quoted_run(text for text, _, _ in analysed)
        previous_reason = None
        for position, ((text, ended, codes), result) in enumerate(zip(analysed, results)):
            decision = refine_exclusion(codes.text, codes.morphemes, result, decide_exclusion(codes.text, result),
                                        codes.matches)
            reason, note = decision.reason, decision.note
            if reason is None and previous_reason is Exclusion.CONDITIONAL and _continues_condition(codes.text):
                reason, note = Exclusion.CONDITIONAL, "continues the alternative of the sentence before"
            reason, note = refine_in_context(codes.morphemes, result, reason, note, sentences[-1] if sentences else None)
            if position == 0 and heading:
                reason, note = Exclusion.NOT_PROCEDURE, "a step heading written before the step's text"
            elif reason in (None, Exclusion.NO_COOKING, Exclusion.COMMENT) and position == 0 and len(analysed) > 1 \
                    and _is_step_title(text, ended, result, results[1:],
                                       all(later_ended for _, later_ended, _ in analysed[1:])):
                reason, note = Exclusion.NOT_PROCEDURE, "a step heading that the step's text then carries out"
            elif position in quoted:
                reason, note = Exclusion.COMMENT, "the cook's words in quotes"
            tasks = result.tasks
            if reason is None and result.opening_restatement and tasks and len(tasks) > 1 and last_operation and \
                    last_operation in (result.opening_restatement, _result_named(tasks[0])) and \
                    not timed_rest(last_operation, last_codes) and \
                    (not result.opening_relative or instructed_in_step and
                     restates_foods(tasks[0].codes, last_codes, tuple(seen_foods))):
                # 「…煮る。」「煮えたら器に盛る」: one simmer; 「…切る。」「肉を切ったまな板は」: one cut (rule 13)
                tasks = tasks[1:]
                result = dataclasses.replace(result, tasks=tasks, flat=sequencer.flat(tasks))
            if reason is None and tasks:
                if not all(t.operation in _DURING_ANOTHER for t in tasks):
                    last_operation = tasks[-1].operation
                    last_codes = tasks[-1].codes
                instructed_in_step = True
                seen_foods.extend(c for t in tasks for c in t.codes if c.type in (CodeType.A, CodeType.F))
            previous_reason = reason
            sentences.append(_sentence_analysis(text=text, morphemes=codes.morphemes,
                                                matches=_with_task_verbs(codes.matches, result.tasks),
                                                tasks=result.tasks, excluded=reason,
                                                flat=result.flat if reason is None else (), note=note))
        if heading and len(sentences) > 1 and _BRACKETED_LABEL.match(sentences[0].text) and \
                all(s.excluded is Exclusion.COMMENT for s in sentences[1:]):
            # 「【昔の分量】…でした。…といわれます。」: a label over remarks only heads a note, no step it carries out
            sentences[0] = dataclasses.replace(sentences[0], excluded=Exclusion.COMMENT,
                                               note="the label of a note whose every sentence is a comment")
        steps.append(StepAnalysis(n=step.n, sentences=tuple(sentences)))
    return RecipeAnalysis(recipe=recipe, steps=tuple(steps), elapsed_s=time.perf_counter() - started)


class _RespellingExtractor:
    """The extractor, reading each sentence with the respellings of vocab/phrases/respellings.tsv applied."""

    def __init__(self, extractor: Extractor):
        self._extractor = extractor

    def extract(self, text: str):
        return self._extractor.extract(respell(text))


def respell(text: str) -> str:
    """Write in kanji the kana verbs UniDic splits into other words (軽くもみ、 → 軽く揉み、).

    A kana form is replaced only where UniDic's tokens begin and end with it (も|み, もん), not right after a
    noun (一度きり: the suffix 〜きり), and the respelled sentence has a verb token starting there: もみじおろし
    (one noun token) stays as written.
    """
    rows = [row for row in _respellings() if row.pattern in text]
    if not rows:
        return text
    for row in rows:
        start = text.find(row.pattern)
        while start >= 0:
            end = start + len(row.pattern)
            tokens = tokenize(text)
            starts, ends = {m.start for m in tokens}, {m.end for m in tokens}
            covering = [m for m in tokens if m.start < end and m.end > start]
            before = [m for m in tokens if m.end == start]
            after_noun = bool(before) and before[-1].pos1 == "名詞"  # 一度きり (only once): a noun's suffix
            read_as_verb = bool(covering) and covering[0].start == start and covering[0].pos1 == "動詞"
            if start in starts and end in ends and not after_noun and not read_as_verb:
                candidate = text[:start] + row.meaning + text[end:]
                respelled = tokenize(candidate)
                if any(m.start == start and m.pos1 == "動詞" for m in respelled) and \
                        any(m.end == end for m in respelled):  # 敷い|て: the verb, then its ending
                    text = candidate
            start = text.find(row.pattern, end)
    return text


@functools.lru_cache(maxsize=1)
def _respellings():
    return default_phrases()["respellings"].rows


def _result_named(task) -> str:
    """The operation whose result the task's verb names (戻す: marinate; vocab/phrases/result_verbs.tsv), or ""
    (「水につけて戻す。」「戻したら軸を取る」: the temporal clause restates the soak, spec 3a rule 13)."""
    if task.verb is None:
        return ""
    return _result_verbs().get(task.verb.word, "")


@functools.lru_cache(maxsize=1)
def _result_verbs() -> dict[str, str]:
    return {row.pattern: row.meaning for row in default_phrases()["result_verbs"].rows}


def _with_task_verbs(matches, tasks):
    """V matches carry the row each task resolved to (取る is trim or skim by its object)."""
    verbs = {(t.verb.start, t.verb.surface): t.verb for t in tasks if t.verb is not None}
    return tuple(_code_match(verbs.get((m.code.start, m.code.surface), m.code), m.first, m.last, m.via)
                 if m.code.type == CodeType.V else m for m in matches)


def _is_step_title(text, ended, result, later_results, rest_punctuated=False) -> bool:
    """Spec 3a rule 9: a short heading (no closing punctuation) whose operations the step then carries out,
    or, when every later sentence of the step is closed by punctuation (``rest_punctuated``), a line that ends
    like a heading and names no food (「煮る」 on a line of its own above 「鍋に…入れて煮立て、…。」), as before a
    space; a line that names a food (「玉ねぎを切る」) is then a heading only when the step carries it out."""
    if ended or len(fold_width(text)) > _TITLE_MAX_CHARS:
        return False
    if not result.tasks:
        # 下ごしらえ, 仕上げ: a heading with no action; 下ごしらえをする: a heading word done as a verb
        return not result.had_verbs and not result.codes_found or _names_a_preparation(text)
    if all(t.complemented for t in result.tasks) and _names_a_preparation(text):
        return True  # 「牛肉の下ごしらえ」: a heading word after 「…の」, not a list of foods to add (V')
    if rest_punctuated and _ends_like_a_heading(text) and \
            not any(c.type in (CodeType.A, CodeType.F) for t in result.tasks for c in t.codes):
        return True
    return _carried_out_later(result, later_results)


def _names_a_preparation(text: str) -> bool:
    """A line that is a heading word of vocab/phrases/headings.tsv, alone or after 「…の」 (牛肉の下ごしらえ,
    ソースの準備), with nothing after it but closing marks or をする (下ごしらえをする)."""
    morphemes = [m for m in tokenize(text) if m.pos1 not in ("補助記号", "空白")]
    if len(morphemes) > 2 and morphemes[-1].key == "為る" and morphemes[-2].surface == "を":
        morphemes = morphemes[:-2]  # 下ごしらえをする, 準備をする
    return bool(morphemes) and _is_fused_heading_noun(morphemes, len(morphemes) - 1)


def _carried_out_later(heading_result, later_results) -> bool:
    """Whether every operation of a heading is one the step's later text instructs."""
    later = {t.operation for other in later_results for t in other.tasks if not t.complemented}
    return all(t.operation in later for t in heading_result.tasks)


# -- step headings (spec 3a rule 9) ---------------------------------------------

# (❶, ➀, ➊: dingbat numbers as chatbot answers write them; width folding would glue one to the word after it, 1玉)
_ENUMERATOR = re.compile(r"^\s*(?:\d{1,2}[.．)）](?!\d)|[(（]\d{1,2}[)）]|[①-⑳❶-❿➀-➓])\s*(?![のをにへでとはもがや、])")
# A heading in brackets alone (【昔の分量】, ＜メモ＞): over remarks only it labels a note.
_BRACKETED_LABEL = re.compile(r"^\s*[【＜<\[［〈《〔][^】＞>\]］〉》〕]{1,20}[】＞>\]］〉》〕]\s*$")
_SPACE = re.compile(r"[ \u3000\t]+")
_HEADING_MARKS = "：:】」』"
_HEADING_DECORATIONS = "■□●○◆◇▼▽▲△♦・"  # a mark before a heading word (■仕上げ); ★ and ☆ are group marks too


def split_heading(pieces, extractor, sequencer):
    """Extract and sequence a step's sentences, splitting a heading off the first (spec 3a rule 9), wherever
    it stands.

    A repeated step number (「4. 4. …」, 「(3)カリッと焼く」) is dropped.  A heading is then the text
    before the first space when it is a listed heading word (準備) or ends with a verb in its
    dictionary form (「野菜を炒める 鍋に…」), or, with no separator at all, the text up to such a verb
    followed by a word, when the rest of the step carries out every operation of the heading
    (「牛乳を加えて煮る牛乳を加えて…」).  ``pieces`` are the step's (text, ended) sentences.  Returns the
    (text, ended, codes) list, its results, and whether the first sentence is now a heading by form.

    The first sentence is extracted only when its codes are needed: a heading found in its text alone (in
    brackets, before a space or a colon) is extracted as its two parts, never as the whole sentence.
    """
    if not pieces:
        return [], [], False
    analysed = [(text, ended, extractor.extract(text)) for text, ended in pieces[1:]]
    later_results = [sequencer.sequence(codes) for _, _, codes in analysed]
    text, ended = pieces[0]
    stripped = _ENUMERATOR.sub("", text, count=1)
    if stripped != text and stripped:
        text = stripped
    first: list = []  # the whole first sentence's (codes, result), once asked for

    def whole():
        if not first:
            codes = extractor.extract(text)
            first.append((codes, sequencer.sequence(codes)))
        return first[0]

    for head, tail, by_form in _heading_candidates(text, lambda: whole()[0]):
        head_codes = extractor.extract(head)
        head_result = sequencer.sequence(head_codes)
        if not by_form and not head_result.tasks:
            continue  # a heading by content carries out operations: no need to read the rest
        tail_codes = extractor.extract(tail)
        tail_result = sequencer.sequence(tail_codes)
        if not by_form:
            if not head_result.tasks or not tail_result.tasks or \
                    not _carried_out_later(head_result, [tail_result] + later_results):
                continue
        return ([(head, False, head_codes), (tail, ended, tail_codes)] + analysed,
                [head_result, tail_result] + later_results, True)
    codes, result = whole()
    return [(text, ended, codes)] + analysed, [result] + later_results, False


_BRACKETED_HEADING = re.compile(
    r"^\s*(【[^】]{1,20}】|[<＜][^<>＜＞]{1,20}[>＞]|[\[［][^\[\]［］]{1,20}[\]］]|〈[^〈〉]{1,20}〉|《[^《》]{1,20}》|"
    r"〔[^〔〕]{1,20}〕|[〜～~][^〜～~]{1,20}[〜～~]|"
    r"([■□●○◆◇▼▽▲△★☆♦])[^■□●○◆◇▼▽▲△★☆♦\s]{1,20}\2)(?=\s*[^\sのをにとではもがや、,.。])")


def _heading_candidates(text: str, codes_of):
    """(head, tail, by_form) splits of a first sentence, most certain first; ``codes_of()`` gives the
    sentence's codes, asked for only after the splits its text alone shows."""
    if opens_a_note(text):
        return  # 「※使用する米粉は…」, 「【注意】片栗粉は…」: a note's label opens a sentence, no title (rules 8, 9)
    bracketed = _BRACKETED_HEADING.match(text)
    if bracketed and text[bracketed.end():].strip():
        # 【下ごしらえ】玉ねぎは…, <たれを作る>ボウルに…, ★下味をつける★肉に…: a heading in brackets or
        # between two marks; 【A】を加える and 【2】の豚肉 (a particle follows) are a group and a reference.
        yield bracketed.group(1).strip(), text[bracketed.end():].strip(), True
    headings = _heading_words()
    space = _SPACE.search(text)
    if space and 0 < space.start() <= _TITLE_MAX_CHARS and text[space.end():].strip():
        head, tail = text[:space.start()].strip(), text[space.end():].strip()
        if "、" not in head and "。" not in head and \
                (head.rstrip(_HEADING_MARKS).lstrip(_HEADING_DECORATIONS) in headings or _ends_like_a_heading(head)):
            yield head, tail, True  # 「■仕上げ 器に盛る」: a heading word after a decoration mark, then a space
    for separator in "：:":
        head, found, tail = text.partition(separator)
        if found and tail.strip() and (head.strip().lstrip(_HEADING_DECORATIONS) in headings or
                                       not any(c in head for c in "、，,。") and
                                       0 < len(head.strip()) <= _TITLE_MAX_CHARS and _ends_in_a_plain_verb(head)):
            yield head.strip(), tail.strip(), True  # 「下準備：…」, 「キャベツを切る：キャベツは…」
    codes = codes_of()
    morphemes = codes.morphemes
    for index, morpheme in enumerate(morphemes[:-1]):
        if morpheme.end > _TITLE_MAX_CHARS:
            break
        following = morphemes[index + 1]
        if following.start != morpheme.end or "、" in text[:morpheme.end]:
            continue
        if _is_plain_verb(morpheme) and following.pos1 in _STARTS_A_CLAUSE and \
                not _heads_a_relative_clause(following):
            # 「牛乳を加えて煮る牛乳を…」, 「ルウを溶かす一度火を止めて…」, 「形を整える巻き終わったら…」: a verb in
            # its dictionary form followed at once by a word that starts a clause.  Before another noun it may be
            # a relative clause (卵を焼くフライパンに, 茹でる湯に): then only by content (the step carries it out).
            certain = _names_a_food(codes, following) and not _names_a_medium(codes, following) or \
                following.pos1 in _CERTAIN_CLAUSE_STARTS or \
                following.pos2 == "数詞" and _is_step_reference(morphemes, index + 1)
            yield text[:morpheme.end], text[morpheme.end:], certain
        elif _is_fused_heading_noun(morphemes, index) and (following.pos1 not in _CONTINUES_A_PHRASE or
                                                           following.pos1 == "接尾辞" and _starts_a_code(codes, following)):
            # 「牛肉の下ごしらえ牛肉は…」, 「仕上げ2の…」; 「盛り付け器に盛り」: UniDic reads 器 as a suffix of
            # 盛り付け, but it is the code word (U) that starts the text
            yield text[:morpheme.end], text[morpheme.end:], True


_STARTS_A_CLAUSE = ("名詞", "接頭辞", "代名詞", "連体詞", "動詞", "副詞")
# After a verb in its dictionary form, an adnominal (同じ鍋に), a verb (巻き終わったら) or an adverb (一気に) cannot
# continue a clause: the verb ended a heading.  A noun may be the head of a relative clause (焼く目安は): only a food
# (煮る牛乳を…) or a step reference (仕上げる2の…) starts the text for certain.
_CERTAIN_CLAUSE_STARTS = ("連体詞", "動詞", "副詞")
_CONTINUES_A_PHRASE = ("助詞", "助動詞", "補助記号", "空白", "接尾辞")


def _names_a_food(codes, morpheme) -> bool:
    """Whether an A or F code (a food or group) starts at ``morpheme``."""
    return any(m.code.type in (CodeType.A, CodeType.F) and m.first < len(codes.morphemes) and
               codes.morphemes[m.first].start == morpheme.start for m in codes.matches)


def _starts_a_code(codes, morpheme) -> bool:
    """Whether a code of any type other than V starts at ``morpheme`` (器 of 盛り付け器に: U)."""
    return any(m.code.type != CodeType.V and m.first < len(codes.morphemes) and
               codes.morphemes[m.first].start == morpheme.start for m in codes.matches)


def _names_a_medium(codes, morpheme) -> bool:
    """パスタを茹でる[お湯に]塩を入れる: a food followed by に/で/へ may be the medium of a relative clause."""
    for match in codes.matches:
        if match.code.type in (CodeType.A, CodeType.F) and match.first < len(codes.morphemes) and \
                codes.morphemes[match.first].start == morpheme.start:
            after = codes.morphemes[match.last] if match.last < len(codes.morphemes) else None
            return after is not None and after.surface in ("に", "で", "へ")
    return False


def _is_step_reference(morphemes, index: int) -> bool:
    """「仕上げる2のブロッコリーを…」: a number followed by の/を/は is a step reference starting a clause."""
    return index + 1 < len(morphemes) and morphemes[index + 1].surface in ("の", "を", "は")


def _is_fused_heading_noun(morphemes, index: int) -> bool:
    """A heading word (準備, 下ごしらえ, 盛り付け) ending at ``index``, alone or after 「…の」 (牛肉の下ごしらえ)."""
    words, longest = _heading_words(), _longest_heading_word()
    joined, found = "", None
    for first in range(index, -1, -1):  # the runs ending at ``index``, shortest first; the longest listed wins
        joined = morphemes[first].surface + joined
        if len(joined) > longest:
            break
        if joined in words:
            found = first
    if found is None:
        return False
    before = morphemes[:found]
    return not before or (before[-1].surface == "の" and
                          all(m.pos1 in ("名詞", "接頭辞", "接尾辞", "助詞") for m in before) and
                          sum(m.pos1 == "助詞" for m in before) == 1)


def _heads_a_relative_clause(noun) -> bool:
    """焼く場合は, 焼くときに, 焼く時間, 焼くことで: a time or formal noun after a verb is what the verb modifies,
    not the first word of the step's text."""
    return noun.pos3 in ("副詞可能", "助数詞可能") or noun.surface in _formal_nouns()


@functools.lru_cache(maxsize=1)
def _formal_nouns() -> frozenset[str]:
    return frozenset(default_phrases()["clause_endings"].patterns("time", "purpose", "formal"))


@functools.lru_cache(maxsize=1)
def _heading_words() -> frozenset[str]:
    return frozenset(default_phrases()["headings"].patterns())


@functools.lru_cache(maxsize=1)
def _longest_heading_word() -> int:
    return max(map(len, _heading_words()), default=0)


def _is_plain_verb(morpheme) -> bool:
    return morpheme.pos1 == "動詞" and morpheme.conj_form.startswith(("終止形", "連体形"))


def _ends_in_a_plain_verb(head: str) -> bool:
    """「キャベツを切る」 before a colon: a verb in its dictionary form ends the text."""
    morphemes = [m for m in tokenize(head) if m.pos1 not in ("補助記号", "空白")]
    return bool(morphemes) and _is_plain_verb(morphemes[-1])


def _ends_like_a_heading(head: str) -> bool:
    """「野菜を炒める」, 「カリッと焼く」: a verb in its dictionary form; 「焼き加減を確認」, 「鶏肉の下ごしらえ」:
    a noun phrase with a particle in it (a bare noun before a space, 「塩 こしょう」, is a list)."""
    morphemes = [m for m in tokenize(head) if m.pos1 not in ("補助記号", "空白")]
    if not morphemes:
        return False
    if _is_plain_verb(morphemes[-1]):
        return True
    if len(morphemes) > 1 and morphemes[-2].pos1 == "動詞" and morphemes[-1].lemma in ("せる", "させる") and \
            morphemes[-1].conj_form.startswith("終止形"):
        return True  # 「味を含ませる」, 「生地を休ませる」: a causative in its dictionary form
    if any(m.pos1 == "助動詞" or m.pos2 == "接続助詞" for m in morphemes):
        return False  # 「一晩漬けたら完成🎉 …」, 「焼いて完成 …」: a clause with a verb before the noun, a sentence
    return morphemes[-1].pos1 == "名詞" and any(m.pos1 == "助詞" and m.surface in ("を", "の", "に", "で")
                                               for m in morphemes[1:-1])


# -- alternatives over several sentences ----------------------------------------


def _continues_condition(text: str) -> bool:
    """「…場合は、…。その際は、…」: a sentence that goes on with the alternative of a conditional one
    (vocab/phrases/continuations.tsv)."""
    return any(pattern in text for pattern in _continuation_words())


@functools.lru_cache(maxsize=1)
def _continuation_words() -> tuple[str, ...]:
    return default_phrases()["continuations"].patterns()


# -- quotations over several sentences --------------------------------------------


def _quoted_run(texts) -> set[int]:
    """Positions of sentences inside a quotation opened in an earlier sentence and not yet closed."""
    inside, positions = False, set()
    for position, text in enumerate(texts):
        if inside:
            positions.add(position)
        opened = sum(text.count(c) for c in "「『") - sum(text.count(c) for c in "」』")
        if not inside and opened > 0 and text.lstrip().startswith(("「", "『")):
            inside = True
        elif inside and opened < 0:
            inside = False
    return positions


def analyze_text(text: str, source: str = "<text>", vocabulary: Vocabulary | None = None) -> RecipeAnalysis:
    """Analyse recipe text in any supported format."""
    return analyze_recipe(parse_recipe_text(text, source), vocabulary)


@collector_paused
def analyze_file(path: str | Path, vocabulary: Vocabulary | None = None) -> RecipeAnalysis:
    """Read and analyse one recipe file (recipe data, JSON-LD or HTML; UTF-8, Shift_JIS or EUC-JP)."""
    return analyze_recipe(read_recipe(path), vocabulary)
