"""What extraction derives from one ingredient name alone, computed once per name a process.

An extractor is made for every recipe, and for each of the recipe's ingredients it tokenises the name and
walks its prefixes and suffixes (short mentions, made components).  Those walks depend on the name (and the
vocabulary) only; ingredient names repeat from recipe to recipe (塩, 砂糖, 豚肉), so the walks are kept here,
in the order the extractor reads them.  What depends on the recipe (the dish's title, the step texts, the other
ingredients) is still decided by the extractor for every recipe.
"""

from __future__ import annotations

import functools

from kitchen_planner.analysis.morphology import tokenize_word
from kitchen_planner.analysis.vocabulary import surface_key
from kitchen_planner.types import CodeType

_NAMES_KEPT = 65536  # distinct names (a few MB at most)


@functools.lru_cache(maxsize=_NAMES_KEPT)
def mention_runs(name: str) -> tuple[tuple[tuple[str, ...], bool], ...]:
    """The key runs of ``name`` that may be a short mention of it, in the extractor's order (per size from 1:
    the suffix, then the prefix), each with whether it is the prefix (the extractor leaves out a prefix that
    names the dish).

    A suffix of ``size`` tokens qualifies when it starts on a noun; a prefix when it is nouns only, two
    characters at least."""
    morphemes = tokenize_word(name)
    keys = tuple(m.key for m in morphemes)
    runs: list[tuple[tuple[str, ...], bool]] = []
    for size in range(1, len(keys)):
        tail = morphemes[-size:]
        if tail[0].pos1 in ("名詞",) and sum(len(m.surface) for m in tail) >= 1:
            runs.append((keys[-size:], False))
        head = morphemes[:size]
        if all(m.pos1 == "名詞" for m in head) and sum(len(m.surface) for m in head) >= 2:
            runs.append((keys[:size], True))
    return tuple(runs)


@functools.lru_cache(maxsize=_NAMES_KEPT)
def food_tails(name: str, vocabulary) -> tuple[tuple[str, str, str], ...]:
    """The proper token suffixes of ``name`` that the vocabulary knows as a food (A or F: ソース of 中濃ソース),
    shortest first: (as written, folded spelling, joined keys)."""
    morphemes = tokenize_word(name)
    tails = []
    for size in range(1, len(morphemes)):
        tail = "".join(m.surface for m in morphemes[-size:])
        if any(e.type in (CodeType.A, CodeType.F) for e in vocabulary.lookup_word(tail)):
            tails.append((tail, surface_key(tail), "".join(m.key for m in morphemes[-size:])))
    return tuple(tails)
