"""Session 14's speed shortcuts give the answers of the code they replace (issue 12; output byte-identical).

- the regular expressions given a lookahead of their first character find what they found without it;
- ``tokenize`` in one loop builds the Morphemes of ``_nodes`` + ``_morpheme``;
- ``reading_fits`` and ``spelled_in_kana`` with each row's forms read once answer as reading them afresh;
- (``exclusions._spans`` with its first-character index: test_speed13's span-gate test, which joins every pattern);
- ``fold_old_kanji``'s gate, the reader's control-character count and the kana compound-verb gate answer as the
  scans they skip.
"""

from __future__ import annotations

import random
import re
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from kitchen_planner.analysis import exclusions, extraction, measures, morphology, reader, variants  # noqa: E402
from kitchen_planner.analysis.morphology import kanji_in, reading_spellings, tokenize  # noqa: E402
from kitchen_planner.analysis.pipeline import load_default_vocabulary  # noqa: E402

# Written for these tests: quantities, durations, step references, old spellings, kana 煮, page pointers.
_SENTENCES = (
    "鍋に水を入れて火にかけ、沸騰したら塩を加えて2分にる。", "ほうれん草を入れて30秒ほどにたら、ざるにあげる。",
    "手順2〜3を繰り返し、1〜2の鍋に戻す。", "3分の1を取り分け、2寸5分に切る。", "大さじ1と1/2の砂糖、お玉1杯の汁。",
    "1分30秒加熱し、180度のオーブンで20〜25分焼く。", "P.12を参照。→p5のたれを使う。", "洗ひ、切つて、さつと煮る。",
    "大さじ一の醤油と十分ほど煮た汁。", "鍋｜なべ《なべ》に油をひく。", "燒いた鹽鮭をほぐす。", "工程3の生地を100gずつ分ける。",
    "ABC 1.5cm 2〜3個 600W", "ステップ2の鍋に入れる。", "", "に", "1", "手順", "にる",
)
_ALPHABET = "0123456789.〜-/分秒時間度のをにでと手順工程ステップ大さじ小カップ杯個gmlWPp.→約十一二三ひふへほはつせてたぷく洗切煮｜|《》あい"


def _random_texts(count: int, seed: int) -> list[str]:
    chooser = random.Random(seed)
    return [''.join(chooser.choice(_ALPHABET) for _ in range(chooser.randint(1, 24))) for _ in range(count)]


def _lookahead_patterns() -> list[tuple[str, re.Pattern]]:
    units = extraction.vocabulary_s_units(load_default_vocabulary())
    return [("variants._BEFORE_CLAUSE_NI", variants._BEFORE_CLAUSE_NI), ("variants._OLD_KANA", variants._OLD_KANA),
            ("variants._QUANTITY", variants._QUANTITY), ("variants._STRAY_BAR", variants._STRAY_BAR),
            ("extraction._FRACTION_OR_LENGTH", extraction._FRACTION_OR_LENGTH),
            ("extraction._STEP_RANGE", extraction._STEP_RANGE), ("extraction._STEP_REF", extraction._STEP_REF),
            ("exclusions._PAGE_POINTER", exclusions._PAGE_POINTER), ("measures.step_quantity_pattern",
                                                                    measures.step_quantity_pattern()),
            ("number_pattern", units.number_pattern), ("compound_duration_pattern", units.compound_duration_pattern)]


def _without_lookahead(pattern: re.Pattern) -> re.Pattern:
    """The pattern with its leading (?=...) taken off (a lookahead of one character class or alternation)."""
    source = pattern.pattern
    assert source.startswith("(?=")
    depth, index = 0, 0
    while True:  # the lookahead's closing bracket
        char = source[index]
        if char == "\\":
            index += 2
            continue
        if char == "[":
            index = source.index("]", index + 2)
        elif char == "(":
            depth += 1
        elif char == ")":
            depth -= 1
            if depth == 0:
                break
        index += 1
    return re.compile(source[index + 1:])


@pytest.mark.parametrize("name", [name for name, _ in _lookahead_patterns()])
def test_a_first_character_lookahead_changes_no_match(name):
    pattern = dict(_lookahead_patterns())[name]
    plain = _without_lookahead(pattern)
    assert plain.pattern != pattern.pattern
    found = 0
    for text in (*_SENTENCES, *_random_texts(3000, seed=14)):
        expected = [(m.span(), m.groups()) for m in plain.finditer(text)]
        assert [(m.span(), m.groups()) for m in pattern.finditer(text)] == expected, text
        assert bool(pattern.search(text)) == bool(plain.search(text))
        found += len(expected)
    assert found > 0  # the texts exercise the pattern


def test_tokenize_builds_the_morphemes_of_nodes_and_morpheme():
    for text in (*_SENTENCES, "  なべに あぶらを いれて", "ジュワ〜っと焼く"):
        for offset in (0, 7):
            expected = tuple(morphology._morpheme(node, surface, start + offset, end + offset)
                             for node, surface, start, end in morphology._nodes(text))
            made = tokenize(text, offset)
            assert made == expected and [vars(m) for m in made] == [vars(m) for m in expected]
            assert [list(vars(m)) for m in made] == [list(vars(m)) for m in expected]  # field order too


def _reading_fits_afresh(entries, morphemes, start, size):
    """reading_fits as it was: every row's spellings, forms and kanji read at each call."""
    tokens = morphemes[start:start + size]
    surface = "".join(token.surface for token in tokens)
    lemma_kanji = kanji_in(tokens[0].lemma or "") if size == 1 else set()
    if size == 1 and not lemma_kanji:
        return entries

    def fits(entry) -> bool:
        if surface not in reading_spellings(entry) or surface in (entry.word, *entry.variants):
            return True
        if size == 1:
            return bool(lemma_kanji & kanji_in("".join((entry.word, *entry.variants))))
        return len(surface) >= 3

    return tuple(entry for entry in entries if fits(entry))


def test_reading_fits_answers_as_reading_every_row_afresh():
    vocabulary = load_default_vocabulary()
    sentences = (*_SENTENCES, "ちゅうびでかねつする", "ラップなしでレンジにかける", "でんしレンジで1ぷんチンする",
                 "たまねぎをうすぎりにする", "しおをふる", "したごしらえをする", "なべにみずをいれる")
    spans = 0
    for text in sentences:
        morphemes = list(tokenize(text))
        keys, surfaces = [m.key for m in morphemes], [m.surface for m in morphemes]
        for start in range(len(morphemes)):
            for size, entries in vocabulary.search_at(keys, surfaces, start):
                assert morphology.reading_fits(entries, morphemes, start, size) == \
                    _reading_fits_afresh(entries, morphemes, start, size)
                joined = [m.surface for m in morphemes[start:start + size]]
                assert morphology.spelled_in_kana(entries, joined) == \
                    (len(joined) >= 2 and len("".join(joined)) >= 3 and
                     any("".join(joined) in reading_spellings(e) for e in entries))
                spans += 1
    assert spans > 20


def test_the_whole_text_gates_answer_as_the_scans_they_skip():
    old_forms = "".join(chr(code) for code in list(variants.old_kanji())[:40])
    for text in (*_SENTENCES, old_forms, "普通の文。" + old_forms[:1]):
        assert variants.fold_old_kanji(text) == text.translate(variants.old_kanji())
    for text in ("text\x00\x01\x02 with\tcontrols\r\n\f", "".join(chr(c) for c in range(40)) * 3, "塩を振る。"):
        assert len(reader._CONTROL_CHARACTER.findall(text)) == \
            sum(1 for ch in text if ord(ch) < 32 and ch not in "\r\n\t\f")
    compounds = extraction._kana_compounds(load_default_vocabulary())
    search = extraction._spelling_search(compounds)
    for text in ("なべにまわしいれる", "たまごをわりいれて", "しおをふる", *_SENTENCES, *compounds):
        assert bool(search(text)) == any(spelling in text for spelling in compounds)
