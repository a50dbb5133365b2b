"""Session 13's speed shortcuts give the answers of the slower code they replace.

- ``PhraseEnding.search`` looks for closing hashtags (卵を入れる #簡単) only in a text with a # or ＃: the tag
  pattern cannot match a text without one, and with one the answer is the one the pattern gives;
- ``phrases._tail_starts`` tries the final particles at a position only when one of them ends there: the positions
  found are those of trying every particle everywhere;
- ``exclusions._spans`` joins tokens for a pattern only from a token whose surface the pattern starts with: the
  spans found are those of joining every pattern from every particle;
- ``Morpheme.__eq__`` compares the two instances' dicts (in C): the answer of the generated field-by-field one.
"""

from __future__ import annotations

import random
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from kitchen_planner.analysis import phrases  # noqa: E402
from kitchen_planner.analysis.phrases import PhraseEnding  # noqa: E402


def _search_ungated(ending: PhraseEnding, text: str) -> bool:
    """PhraseEnding.search as it was before the gate: the tag pattern searched in every text."""
    ends = [len(text)] + ([len(text) - 1] if text.endswith("\n") else [])
    tags = phrases._HASHTAG_TAIL.search(text)
    if tags is not None and tags.start() > 0:
        ends = [tags.start()]
    return any(text.endswith(ending.phrases or ("",), 0, position)
               for end in ends for position in phrases._tail_starts(text, end))


def test_hashtag_gate_answers_as_the_ungated_search():
    # the test's own pieces: tags with and without a number, spaces of both widths, full-width digits, marks
    pieces = ["焼く", "混ぜる", "ね", "よ", "♪", "。", " ", "\u3000", "\n", "#", "＃", "簡単", "1", "１", "作り置き",
              "#1", "＃２", "です", "！"]
    ending = PhraseEnding(("焼く", "混ぜる"))
    randomness = random.Random(13)
    tagged = untagged = 0
    for _ in range(4000):
        text = "".join(randomness.choice(pieces) for _ in range(randomness.randint(0, 8)))
        if "#" not in text and "＃" not in text:
            assert phrases._HASHTAG_TAIL.search(text) is None, text  # the gate's premise
            untagged += 1
        else:
            tagged += 1
        assert ending.search(text) == _search_ungated(ending, text), text
    assert tagged > 500 and untagged > 500
    assert ending.search("卵を焼く #簡単") and not ending.search("卵を焼く #簡単 ね。です美味")


def _tail_starts_every_particle(text: str, end: int) -> list[int]:
    """phrases._tail_starts as it was before the gate: every particle tried at every position found."""
    start = end
    while start > 0 and phrases._is_closing(text[start - 1]):
        start -= 1
    found = list(range(start, end + 1))
    pending = list(found)
    while pending:
        position = pending.pop()
        for particle in phrases._FINAL_PARTICLES:
            before = position - len(particle)
            if before >= 0 and text.startswith(particle, before) and before not in found:
                found.append(before)
                pending.append(before)
    return found


def test_tail_starts_gate_finds_what_trying_every_particle_finds():
    """_tail_starts tries the particles at a position only when one of them ends there: the same positions, in the
    same order, on random texts of particles, closing marks and words."""
    pieces = [*phrases._FINAL_PARTICLES, "。", "！", "♪", "🎉", " ", "\n", "焼く", "す", "で", "ねえ", "よね"]
    randomness = random.Random(1313)
    with_particles = 0
    for _ in range(4000):
        text = "".join(randomness.choice(pieces) for _ in range(randomness.randint(0, 7)))
        for end in {len(text), max(0, len(text) - 1)}:
            expected = _tail_starts_every_particle(text, end)
            assert phrases._tail_starts(text, end) == expected, (text, end)
            closing = end - next(k for k in range(end, -1, -1) if k == 0 or not phrases._is_closing(text[k - 1]))
            with_particles += len(expected) > closing + 1
    assert with_particles > 500  # texts where a particle was stepped over, not only closing marks


def _spans_every_pattern(morphemes, patterns):
    """exclusions._spans as it was before the gate: every pattern joined from every particle or auxiliary."""
    for i, first in enumerate(morphemes):
        if first.pos1 not in ("助詞", "助動詞"):
            continue
        for pattern in patterns:
            joined, k = "", i
            while k < len(morphemes) and len(joined) < len(pattern):
                joined += morphemes[k].surface
                k += 1
            if joined == pattern and all(m.pos2 != "格助詞" and m.pos1 in ("助詞", "助動詞") for m in morphemes[i:k]):
                yield i, k
                break


def test_span_gate_finds_what_joining_every_pattern_finds():
    """exclusions._spans joins a pattern's tokens only from a token its pattern starts with: the same spans, on
    random sentences of reasons, concessions and other endings, with the tables' patterns and the test's own
    (an empty one included)."""
    from kitchen_planner.analysis import exclusions
    from kitchen_planner.analysis.morphology import tokenize

    shapes = exclusions._shapes()
    pattern_sets = (shapes.reasons, shapes.concessions, ("ので", "から", "けん", "ても", ""), ("", "ので"))
    pieces = ["焼く", "ので", "から", "炒めてから", "けん", "ね", "煮ても", "いいよ", "、", "。", "でも", "のでね", "ます",
              "ですから", "固まってしまう", "なので", "で"]
    randomness = random.Random(131313)
    found = 0
    for _ in range(600):
        tokens = tokenize("".join(randomness.choice(pieces) for _ in range(randomness.randint(1, 6))))
        for patterns in pattern_sets:
            expected = list(_spans_every_pattern(tokens, patterns))
            assert list(exclusions._spans(tokens, patterns)) == expected, ([t.surface for t in tokens], patterns)
            found += len(expected)
    assert found > 300


def test_morpheme_equality_is_the_field_by_field_comparison():
    """Morpheme.__eq__ compares the instances' dicts: the answer of comparing every field in order, for tokens of
    a sentence (built by the tagger's fast path), their dataclasses.replace copies (built by __init__), pickled
    copies and copies differing in one field; not equal to another type; equal values hash alike."""
    import dataclasses
    import pickle

    from kitchen_planner.analysis.morphology import tokenize
    from kitchen_planner.types import Morpheme

    def fields(m):
        return tuple(getattr(m, f.name) for f in dataclasses.fields(Morpheme))

    tokens = list(tokenize("鍋に油を熱し、玉ねぎを弱火で炒める。"))
    values = tokens + [dataclasses.replace(m) for m in tokens] + [pickle.loads(pickle.dumps(m)) for m in tokens]
    for m in tokens:
        for name in ("surface", "key", "pos1", "conj_form", "reading", "start", "end"):
            value = getattr(m, name)
            values.append(dataclasses.replace(m, **{name: value + 1 if isinstance(value, int) else value + "x"}))
    equal = 0
    for a in values:
        for b in values:
            assert (a == b) is (fields(a) == fields(b)) and (a != b) is (fields(a) != fields(b))
            if a == b:
                assert hash(a) == hash(b)
                equal += 1
    assert equal >= 3 * 3 * len(tokens)  # each token equals its two copies and itself
    assert tokens[0] != fields(tokens[0]) and tokens[0].__eq__("鍋") is NotImplemented
