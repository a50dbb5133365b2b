"""The vocabulary's span search as one automaton over tokens (issue 12: analysis speed).

``Vocabulary.search_at`` finds the forms that start at a token by two walks from it: one along the tokens'
lemma keys through the key index, one along their joined spelling through the spelling index, each stopping
as soon as no form starts with what it has read.  What it returns depends only on the (key, surface) pairs
the walks read, so the automaton here makes each of those walks once: a state is what both walks know after
reading some tokens from a start (the key run and the spelling read, the rows found at each length, which
walks can still grow), and its transitions, made the first time a (key, surface) pair follows it, lead to
the state after one more token.  A search is then one dictionary look-up per token read, and its answer is
the state's, made once.  States are made lazily and dropped all together past :data:`STATES_LIMIT` (memory
stays flat over any number of recipes); the answers are those of ``search_at``, value for value (tested).
"""

from __future__ import annotations

#: States kept before the automaton starts afresh (about 360 bytes each: 7 MB at most, under the 16 MiB of
#: bench_analysis.py's flat-memory test over distinct recipes; one pass over the
#: 219 development recipes makes about 6,500).
STATES_LIMIT = 20_000


class _State:
    """What both walks know after ``depth`` tokens from a start."""

    __slots__ = ("depth", "key_run", "by_keys", "joined", "by_length", "following", "answer")

    def __init__(self, depth, key_run, by_keys, joined, by_length, done):
        self.depth = depth  # tokens read
        self.key_run = key_run  # the key run read, or None once no form's keys start with it
        self.by_keys = by_keys  # the key index of the first key's shard
        self.joined = joined  # the surfaces read, or None once no form's spelling starts with them
        self.by_length = by_length  # number of tokens -> rows found so far (lists shared with earlier states)
        # (key, surface) of the next token -> the state after it; None when neither walk can grow (done): the
        # answer is then the same whatever follows
        self.following: dict | None = None if done else {}
        self.answer: list | None = None  # (number of tokens, entries), longest first, once asked for


class SpanAutomaton:
    """``Vocabulary.search_at``'s answers, each walk made once per sequence of tokens (module docstring)."""

    def __init__(self, vocabulary):
        self._vocabulary = vocabulary
        self._starts: dict[tuple[str, str], _State] = {}  # (key, surface) of the first token -> its state
        self._states = 0

    def matches_at(self, keys: list[str], surfaces: list[str], start: int) -> list:
        """Every match starting at token ``start``, longest first: (number of tokens, entries)."""
        count = len(keys)
        if start >= count:
            return []
        if start < 0 or len(surfaces) != count:
            return self._vocabulary.search_at(keys, surfaces, start)  # not what a sentence gives: the walks
        state = self._starts.get((keys[start], surfaces[start]))
        if state is None:
            state = self._first(keys[start], surfaces[start])
        index = start + 1
        following = state.following
        while following is not None and index < count:  # None: neither walk can grow
            step = following.get((keys[index], surfaces[index]))
            state = step if step is not None else self._next(state, keys[index], surfaces[index])
            following = state.following
            index += 1
        answer = state.answer
        if answer is None:
            answer = state.answer = self._answer(state.by_length)
        return answer[:]  # a list of the caller's own, as the walks return

    def _kept(self) -> None:
        """Count one more state; past the limit, start afresh."""
        self._states += 1
        if self._states > STATES_LIMIT:
            self._starts.clear()
            self._states = 1

    def _first(self, key: str, surface: str) -> _State:
        """The state after the first token (none at all when no form starts with it)."""
        vocabulary = self._vocabulary
        may_start = vocabulary._starts.get((key, surface))
        if not (may_start or may_start is None and vocabulary.may_start_at(key, surface)):
            state = _State(1, None, None, None, {}, True)
            state.answer = []
        else:
            first = key[:1]
            by_keys = (vocabulary._opened.get(first) or vocabulary._shard(first))[0]
            state = self._read(_State(0, (), by_keys, "", {}, False), key, surface)
        self._kept()
        self._starts[key, surface] = state
        return state

    def _next(self, state: _State, key: str, surface: str) -> _State:
        """The state after ``state`` and one more token, made once."""
        made = self._read(state, key, surface)
        self._kept()
        state.following[key, surface] = made
        return made

    def _read(self, state: _State, key: str, surface: str) -> _State:
        """Both walks of ``search_at`` one token further (the key walk first, then the spelling walk)."""
        vocabulary = self._vocabulary
        depth = state.depth + 1
        by_length = state.by_length  # copied before a length is added (a state's own is never changed after)
        key_run = state.key_run
        if key_run is not None and depth <= vocabulary.max_tokens:
            key_run = key_run + (key,)
            ending = state.by_keys.get(key_run)
            if ending is None:
                key_run = None  # no form's key sequence starts with this run
            elif ending:
                by_length = dict(by_length)
                by_length[depth] = list(ending)
        else:
            key_run = None
        joined = state.joined
        if joined is not None and depth <= vocabulary.max_tokens + 2:
            joined += surface
            hits, going_on = vocabulary._spellings.get(joined) or vocabulary._spelling_state(joined)
            if hits is None:
                if not going_on:
                    joined = None  # no form is spelled starting with this text
            else:
                bucket = by_length.get(depth)
                if bucket is None:  # (else the key walk's list of this length, already this state's own)
                    by_length = dict(by_length)
                    bucket = by_length[depth] = []
                bucket.extend(row for row in hits if row not in bucket)
        else:
            joined = None
        done = (key_run is None or depth >= vocabulary.max_tokens) and \
            (joined is None or depth >= vocabulary.max_tokens + 2)
        return _State(depth, key_run, state.by_keys, joined, by_length, done)

    def _answer(self, by_length: dict[int, list[int]]) -> list:
        """The (number of tokens, entries) of the rows found, longest first, as ``search_at`` builds them."""
        if not by_length:
            return []
        vocabulary = self._vocabulary
        entries_of = vocabulary._entries_of
        found = []
        for length in sorted(by_length, reverse=True):
            rows = tuple(by_length[length])
            entries = entries_of.get(rows)
            if entries is None:
                entries = entries_of[rows] = tuple(vocabulary._made[row] or vocabulary._entry(row) for row in rows)
            found.append((length, entries))
        return found
