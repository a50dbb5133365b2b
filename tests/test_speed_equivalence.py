"""The shortcuts taken for speed give the answers of the slower code they skip.

- ``fold_width`` translates only when a character to translate is there: equal to translating always;
- ``Vocabulary.matches_at`` returns at once at a token that ``may_start_at`` says starts nothing: equal to the
  full search there; and its search, which stops growing a run as soon as no form starts with it and keeps
  what it learnt of each run of surfaces, finds what looking up every run of every length finds;
- the Sequencer's per-row tables (made once from the vocabulary) answer as parsing the rows did, and its
  conditional-marker pre-filter skips only items that have no marker;
- (session 10) ``matches_at``'s automaton (spanautomaton.py) answers as ``search_at``'s walks at every start of
  real sentences, warm or cold, cut short by the sentence's end, and after it starts afresh;
- (session 8) the sentence-ending tables' particle-tail memo, the digit gate of the number patterns, the
  per-name walks of ingredient names and ``lookup_word``'s per-word answers give what computing afresh gives.
"""

from __future__ import annotations

import random
import sys
import unicodedata
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from kitchen_planner.analysis import textnorm  # noqa: E402
from kitchen_planner.analysis.morphology import tokenize  # noqa: E402
from kitchen_planner.analysis.pipeline import load_default_vocabulary  # noqa: E402
from kitchen_planner.analysis.vocabulary import Vocabulary, surface_key  # noqa: E402

# Characters fold_width handles specially, their neighbours, and ordinary recipe text.
_ALPHABET = "❶❷❿①⑳～~∼〰〜ｱｶﾞＡａ１２（）　 塩をかける。ABCﾟ" + "".join(chr(c) for c in range(0x2770, 0x2782))


def _fold_always(text: str) -> str:
    """fold_width as it was: both translations applied to every text."""
    return unicodedata.normalize("NFKC", text.translate(textnorm._NEGATIVE_CIRCLED)).translate(textnorm._WAVE_DASHES)


def test_fold_width_equals_translating_every_text():
    generator = random.Random(12)
    for _ in range(5000):
        text = "".join(generator.choice(_ALPHABET) for _ in range(generator.randint(0, 12)))
        assert textnorm.fold_width(text) == _fold_always(text), text


_SENTENCES = ("フライパンにサラダ油を熱し、中火で玉ねぎを炒める。", "ボウルに卵を割りほぐし、牛乳と砂糖を加えてよく混ぜる。",
              "鍋に湯を沸かして塩少々を入れ、パスタを袋の表示どおりにゆでる。", "器に盛り付けて、お好みで小ねぎを散らしたら完成です。",
              "弱火にして蓋をし、10分ほど蒸し焼きにする。")


class _SaysYes(dict):
    """A may-start cache whose every answer is yes (matches_at reads its answers there before asking)."""

    def get(self, key, default=None):
        return True


def _full_search(vocabulary: Vocabulary, keys, surfaces, start):
    """matches_at without its shortcut: the same walks (search_at) on a vocabulary whose may_start_at, and the cache
    of its answers, always say yes."""
    original, answers = vocabulary.may_start_at, vocabulary._starts
    object.__setattr__(vocabulary, "may_start_at", lambda key, surface: True)
    object.__setattr__(vocabulary, "_starts", _SaysYes())
    try:
        return vocabulary.search_at(keys, surfaces, start)
    finally:
        object.__delattr__(vocabulary, "may_start_at")
        object.__setattr__(vocabulary, "_starts", answers)
        assert vocabulary.may_start_at == original


def test_matches_at_shortcut_equals_the_full_search():
    vocabulary = load_default_vocabulary()
    skipped = 0
    for sentence in _SENTENCES:
        morphemes = tokenize(sentence)
        keys, surfaces = [m.key for m in morphemes], [m.surface for m in morphemes]
        for start in range(len(morphemes) + 1):
            fast = vocabulary.matches_at(keys, surfaces, start)
            assert fast == _full_search(vocabulary, keys, surfaces, start), (sentence, start)
            skipped += start < len(morphemes) and not vocabulary.may_start_at(keys[start], surfaces[start])
    assert skipped > 10  # the shortcut was taken (particles, marks), not only the full search


def _every_run(vocabulary: Vocabulary, keys, surfaces, start):
    """matches_at by brute force: every run of keys and of surfaces from ``start`` looked up in the index."""
    by_length: dict[int, list] = {}
    for length in range(1, vocabulary.max_tokens + 1):
        if start + length <= len(keys):
            run = tuple(keys[start:start + length])
            rows = vocabulary._shard(run[0][:1])[0].get(run)
            if rows:
                by_length[length] = list(rows)
    for length in range(1, vocabulary.max_tokens + 3):
        if start + length <= len(surfaces):
            spelled = surface_key("".join(surfaces[start:start + length]))
            for row in vocabulary._shard(spelled[:1])[1].get(spelled, ()):
                if row not in by_length.setdefault(length, []):
                    by_length[length].append(row)
    return [(length, tuple(vocabulary._entry(row) for row in by_length[length]))
            for length in sorted(by_length, reverse=True) if by_length[length]]


def test_matches_at_finds_what_every_run_finds():
    vocabulary = load_default_vocabulary()
    found = 0
    for sentence in _SENTENCES * 2:  # twice: the second time from what the first one cached
        morphemes = tokenize(sentence)
        keys, surfaces = [m.key for m in morphemes], [m.surface for m in morphemes]
        for start in range(len(morphemes)):
            fast = vocabulary.matches_at(keys, surfaces, start)
            assert fast == _every_run(vocabulary, keys, surfaces, start), (sentence, start)
            found += bool(fast)
    assert found > 20


# -- sequencing: per-row answers made once, and the conditional-marker pre-filter ---------------------------------

def test_sequencer_row_tables_give_what_parsing_each_row_gives():
    """The Sequencer's tables made at load (first unconditioned V row per operation, S kind and ops per id, V
    depends per row) answer as reading the rows' attributes on every call did."""
    from kitchen_planner.analysis.sequencing import Sequencer
    from kitchen_planner.types import Code, CodeType

    vocabulary = load_default_vocabulary()
    sequencer = Sequencer(vocabulary)
    v_rows = vocabulary.entries(CodeType.V)
    for operation in {e.attribute("operation") for e in v_rows} | {"no-such-operation"}:
        scanned = next((e for e in v_rows if e.attribute("operation") == operation and not e.attribute("when")), None)
        assert sequencer._operation_entry(operation) is scanned, operation
    for entry in v_rows:
        assert sequencer._depends(entry) == set(filter(None, entry.attribute("depends").split(","))), entry.word
    s_rows = vocabulary.entries(CodeType.S)
    assert any(e.attribute("ops") for e in s_rows), "some S rows limit their operations"
    for entry in s_rows:
        code = Code(CodeType.S, entry.id, entry.word, entry.word)
        ops = [o.strip() for o in entry.attribute("ops").split(",") if o.strip()]
        for operation in ("add", "bake", "cut", "mix", "simmer", "stir_fry"):
            excluded = {o[1:] for o in ops if o.startswith("!")}
            allowed = {o for o in ops if not o.startswith("!")}
            parsed = not ops or (operation not in excluded and (not allowed or operation in allowed))
            assert sequencer._s_allowed(code, operation) == parsed, (entry.word, operation)
        assert sequencer._is_adverb(code) == (entry.attribute("kind") in ("manner", "degree")), entry.word


@pytest.mark.parametrize("table_starts", [True, False], ids=["table-first-characters", "no-table-rows"])
def test_conditional_marker_prefilter_skips_only_items_without_a_marker(monkeypatch, table_starts):
    """Sequencer.sequence asks _conditional_marker only of items its pre-filter lets through; every item it
    skips is one for which _conditional_marker answers ''.  Also with a conditionals table that starts no
    item (then the words and endings _conditional_marker names alone are what the filter must let through)."""
    import dataclasses

    from kitchen_planner.analysis import sequencing
    from kitchen_planner.analysis.extraction import Extractor
    from kitchen_planner.analysis.reader import parse_recipe_text

    if not table_starts:
        rules = dataclasses.replace(sequencing._rules(), conditional_starts=frozenset())
        monkeypatch.setattr(sequencing, "_rules", lambda: rules)

    texts = _SENTENCES + ("もし固ければ、水を足す。", "お好みで七味をふる。", "時間があれば一晩寝かせる。",
                          "焦げそうな場合は火を弱める。", "ゆるければ片栗粉を足し、なければ小麦粉でよい。",
                          "セロリがあれば、筋を取って切る。", "辛いのが好きなら唐辛子を加える。")
    recipe = parse_recipe_text("[材料]\n水 100ml\n\n[作り方]\n1. " + "\n2. ".join(texts) + "\n", "<test>")
    extractor = Extractor(load_default_vocabulary(), recipe)
    starts = sequencing._rules().conditional_starts
    marked = 0
    for text in texts:
        items = list(extractor.extract(text).items)
        for index, item in enumerate(items):
            surface = item.surface
            let_through = item.kind not in sequencing._NEVER_MARKERS and (
                not surface or surface[0] in starts or surface in sequencing._OTHER_MARKERS or
                surface.endswith(sequencing._MARKER_ENDINGS))
            answer = sequencing._conditional_marker(items, index, text)
            marked += bool(answer)
            assert let_through or answer == "", (text, surface, answer)
    assert marked >= (5 if table_starts else 3), "the sentences have conditional markers"


# -- session 8 shortcuts ------------------------------------------------------------------------------------

def test_particle_tail_memo_answers_as_computing_afresh():
    """The last (text, end) answer of ``_particle_tail_starts`` is given again only for the same text and end."""
    from kitchen_planner.analysis import phrases

    rng = random.Random(8)
    pieces = ["ね", "よ", "です", "ますよ", "ね♪", "！", "。", "\n", "焼く", "美味しい", "か"]
    texts = ["".join(rng.choice(pieces) for _ in range(rng.randint(0, 6))) for _ in range(300)]
    for text in texts + texts[::-1]:
        for end in (len(text), max(0, len(text) - 1), len(text)):
            assert phrases._particle_tail_starts(text, end) == tuple(phrases._tail_starts(text, end))
    phrases_ending = ("美味しい", "焼く")
    ending = phrases.PhraseEnding(phrases_ending)

    def afresh(text):
        ends = [len(text)] + ([len(text) - 1] if text.endswith("\n") else [])
        return any(text.endswith(phrases_ending, 0, position) for end in ends
                   for position in phrases._tail_starts(text, end))

    for text in texts:  # asked twice in a row, then after another text: the answer computed afresh each time
        assert ending.search(text) == ending.search(text) == afresh(text)
        ending.search("美味しいですよ♪")
        assert ending.search(text) == afresh(text)
    assert any(afresh(text) for text in texts) and not all(afresh(text) for text in texts)


def test_digit_gate_skips_only_sentences_the_number_patterns_cannot_match():
    """_special_spans searches its number, quantity and step patterns only in text with a digit: none of them
    matches anywhere in a text without one."""
    from kitchen_planner.analysis import extraction

    units = extraction.vocabulary_s_units(load_default_vocabulary())
    patterns = (units.compound_duration_pattern, units.number_pattern, extraction._QUANTITY,
                extraction._STEP_RANGE, extraction._STEP_REF)
    rng = random.Random(12)
    alphabet = "大さじ小分秒時間度回個枚杯〜-~ のをに手順工程ステップ( )【】%gml.半/" + "一二三十"
    for _ in range(3000):
        text = "".join(rng.choice(alphabet) for _ in range(rng.randint(1, 20)))
        assert not extraction._DIGIT.search(text)
        assert not any(pattern.search(text) for pattern in patterns), text
    for text in ("大さじ1", "3分", "1分30秒", "2の鍋", "手順2", "1〜3を", "１０分"):  # and with one they do
        folded = extraction.fold_width(text)
        assert extraction._DIGIT.search(folded) and any(pattern.search(folded) for pattern in patterns)


def test_per_name_walks_equal_walking_the_name_again():
    """namecache's short-mention runs and food tails, kept per name, are what the extractor's walk gives."""
    from kitchen_planner.analysis.extraction import CodeType
    from kitchen_planner.analysis.morphology import tokenize_word
    from kitchen_planner.analysis.namecache import food_tails, mention_runs

    vocabulary = load_default_vocabulary()
    for name in ("鶏もも肉", "中濃ソース", "薄口しょうゆ", "ホットケーキミックス", "塩", "合いびき肉", "カレールウ",
                 "豚バラ薄切り肉", "トマトケチャップ", "むね肉"):
        morphemes = tokenize_word(name)
        keys = tuple(m.key for m in morphemes)
        walked = []
        for size in range(1, len(keys)):
            tail = morphemes[-size:]
            if tail[0].pos1 == "名詞" and sum(len(m.surface) for m in tail) >= 1:
                walked.append((keys[-size:], False))
            head = morphemes[:size]
            if all(m.pos1 == "名詞" for m in head) and sum(len(m.surface) for m in head) >= 2:
                walked.append((keys[:size], True))
        assert mention_runs(name) == tuple(walked)
        tails = []
        for size in range(1, len(morphemes)):
            tail = "".join(m.surface for m in morphemes[-size:])
            if any(e.type in (CodeType.A, CodeType.F) for e in vocabulary.lookup_word(tail)):
                tails.append((tail, surface_key(tail), "".join(m.key for m in morphemes[-size:])))
        assert food_tails(name, vocabulary) == tuple(tails)
    assert any(food_tails(name, vocabulary) for name in ("中濃ソース", "薄口しょうゆ"))  # the walk finds some


def test_lookup_word_answers_once_per_word_as_looking_up_afresh():
    """Vocabulary.lookup_word keeps its answer per word: the same entries as the look-up it skips, and the kept
    answers are not pickled with the vocabulary."""
    import pickle

    vocabulary = load_default_vocabulary()
    words = ("塩", "しょうゆ", "醤油", "フライパン", "切る", "きる", "焼き", "中濃ソース", "ソース", "ＨＭ", "存在しない語", "")
    for word in words + words:
        assert vocabulary.lookup_word(word) == vocabulary._lookup_word(word)
    assert any(vocabulary.lookup_word(word) for word in words) and not vocabulary.lookup_word("存在しない語")
    assert "_words" not in pickle.loads(pickle.dumps(vocabulary)).__getstate__()


# -- session 10: the span search's automaton ---------------------------------------------------------------------

def _dev_sentences(count: int) -> list[str]:
    """Step sentences of the development recipes (../shared/recipes and tests/data/devset), ``count`` at most."""
    from kitchen_planner.analysis.reader import read_recipe
    from kitchen_planner.analysis.textnorm import split_sentences
    from kitchen_planner.errors import KitchenPlannerError

    root = Path(__file__).resolve().parents[1]
    sentences: list[str] = []
    for folder in (root.parent / "shared/recipes", root / "tests/data/devset"):
        for path in sorted(folder.glob("*.txt")) if folder.is_dir() else ():
            try:
                recipe = read_recipe(path)
            except KitchenPlannerError:
                continue
            sentences.extend(text for step in recipe.steps for text, _ in split_sentences(step.text))
            if len(sentences) >= count:
                return sentences[:count]
    return sentences


def _compare_automaton(vocabulary: Vocabulary, sentences) -> int:
    """Assert matches_at == search_at at every start (and past the end) of each sentence, and of each sentence
    cut before its last two tokens (a walk stopped by the end); returns how many starts found something."""
    found = 0
    for sentence in sentences:
        morphemes = tokenize(sentence)
        keys, surfaces = [m.key for m in morphemes], [m.surface for m in morphemes]
        for cut in (len(keys), max(0, len(keys) - 2)):
            for start in range(cut + 1):
                fast = vocabulary.matches_at(keys[:cut], surfaces[:cut], start)
                assert fast == vocabulary.search_at(keys[:cut], surfaces[:cut], start), (sentence, cut, start)
                found += bool(fast)
    return found


def test_span_automaton_answers_as_the_walks():
    from kitchen_planner.analysis.spanautomaton import SpanAutomaton

    vocabulary = load_default_vocabulary()
    sentences = list(_SENTENCES) + _dev_sentences(150)
    object.__setattr__(vocabulary, "_automaton", SpanAutomaton(vocabulary))  # cold: every state made here
    cold = _compare_automaton(vocabulary, sentences)
    warm = _compare_automaton(vocabulary, sentences)  # warm: from the states the first pass made
    assert cold == warm > 200
    assert vocabulary._automaton._states > 100  # the answers came from the automaton's states


def test_span_automaton_starts_afresh_past_its_limit(monkeypatch):
    from kitchen_planner.analysis import spanautomaton

    vocabulary = load_default_vocabulary()
    monkeypatch.setattr(spanautomaton, "STATES_LIMIT", 7)
    automaton = spanautomaton.SpanAutomaton(vocabulary)
    object.__setattr__(vocabulary, "_automaton", automaton)
    try:
        assert _compare_automaton(vocabulary, _SENTENCES) > 10
        assert 1 <= automaton._states <= 7 and len(automaton._starts) <= 7  # memory bounded
    finally:
        object.__setattr__(vocabulary, "_automaton", None)


def test_span_automaton_returns_a_list_of_the_callers_own():
    vocabulary = load_default_vocabulary()
    morphemes = tokenize("フライパンにサラダ油を熱する。")
    keys, surfaces = [m.key for m in morphemes], [m.surface for m in morphemes]
    first = vocabulary.matches_at(keys, surfaces, 0)
    assert first
    first.clear()  # a caller changing its answer changes no later answer
    assert vocabulary.matches_at(keys, surfaces, 0) == vocabulary.search_at(keys, surfaces, 0) != []
    # keys and surfaces of unequal lengths (no sentence gives them) take the walks
    assert vocabulary.matches_at(keys, surfaces[:2], 0) == vocabulary.search_at(keys, surfaces[:2], 0)
