"""Session 13's speed shortcuts give the answers of the slower code they replace.

- ``PhraseEnding.search`` looks for closing hashtags (卵を入れる #簡単) only in a text with a # or ＃: the tag
  pattern cannot match a text without one, and with one the answer is the one the pattern gives.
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
