"""Sparse, timed controller points: the fewest points whose joint-linear moves stay in the verified corridor.

The controller's ``move`` (job file) and ``Move P, J(...)`` (PacScript) are PTP moves: every joint interpolates
linearly from the previous point to the next, so the arm's path is the straight joint-space segment (a chord)
between consecutive points, apart from the corner a blend (``@P``) cuts.  :func:`sparse_points` keeps, along every
stretch of motion between events, the fewest of the plan's timed samples such that each chord

- deviates from the planned samples it skips by at most ``corridor_deg`` (any joint, deg), and
- passes the independent verifier's continuous check in its own model (clearance margin over the swept motion,
  held contents upright), with the hold state of that moment,

choosing greedily the farthest sample that passes (an exponential then binary search on the end sample, each
candidate checked).  Each point keeps the plan's time, so each move's duration is the retimed trajectory's.

Speed (DENSO's ``Speed``, a percentage of the joint speed limits): a PTP move at speed s moves its slowest axis
(the one needing the most time, ``|dq_j| / v_max_j``) at s % of that axis's limit; the speed written is the
smallest integer percentage at which the move takes no longer than the plan's duration for it,
``ceil(100 * max_j(|dq_j| / v_max_j) / T)`` within 1..100 (accelerations excluded: with pass-through moves the
controller does not stop between points).  T is the plan's *moving* time between the two points: the plan's idle
stretches between its segments (a ``wait``'s seconds, the gripper's time after a grip), which the controller
spends in its own ``wait`` and ``grip`` commands before the move starts, are not part of it (counted in, the move
after a 180 s wait ran at 4 % of the speed it was planned at).

Blend (``@P``) or exact stop (``@0``): every event (grip, wait, change) and both ends stop exactly; an interior
point blends when the corner the controller may cut fits in the verifier's local budget
(:meth:`Verifier.blend_budgets`).  The whole result is verified again as written (:mod:`program`): the chords
checked here are already those between the configurations as written (rounded and read back), so that check walks
the same chords and takes the measurements of a configuration in the same state from this walk's memo.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from kitchen_planner.errors import KitchenPlannerError
from kitchen_planner.types import Plan
from kitchen_planner.verification.path import ExecutedPath, GripEvent, PathPoint, note_segment, segment_labels

DEFAULT_CORRIDOR_DEG = 3.0


@dataclass(frozen=True, eq=False)
class SparsePoint:
    """One commanded configuration (model rad) at the plan's time (s), its segment, blend flag, speed (%)."""

    q: np.ndarray
    time_s: float
    segment: int
    blend: bool
    speed: int
    events: tuple[int, ...] = ()  # the plan's event segments (grip, change, wait) that happen at this point
    grip_widths: tuple[tuple[int, float], ...] = ()  # (event segment, commanded opening m: where the fingers
    # touch the object closing on it in the verifier's model; fully open for an open)


def speed_percent(q_from: np.ndarray, q_to: np.ndarray, duration_s: float, v_max: np.ndarray) -> int:
    """DENSO's speed (integer %) at which a PTP move from q_from to q_to (rad) takes ``duration_s`` (s)."""
    needed = float(np.max(np.abs(np.asarray(q_to) - np.asarray(q_from)) / np.asarray(v_max)))
    if duration_s <= 0.0:
        return 100
    return int(min(100, max(1, math.ceil(100.0 * needed / duration_s - 1e-9))))


def idle_stretches(plan: Plan) -> list[tuple[float, float]]:
    """The plan's time (s) between the end of one segment and the start of the next, where it is idle: (start,
    end) of each, in order."""
    out = []
    for before, after in zip(plan.segments[:-1], plan.segments[1:]):
        start, end = float(before.times[-1]), float(after.times[0])
        if end > start:
            out.append((start, end))
    return out


def moving_time_s(t0: float, t1: float, idle: list[tuple[float, float]]) -> float:
    """The plan's time (s) from t0 to t1 less its idle stretches in between."""
    return (t1 - t0) - sum(max(0.0, min(t1, end) - max(t0, start)) for start, end in idle)


def _runs(plan: Plan):
    """Stretches of motion between events: lists of (segment index, times, positions) and the event segments."""
    samples = []  # (t, q, segment)
    stops = set()  # sample indices where the arm must stop exactly
    events = []  # (sample index, segment index)
    for i, seg in enumerate(plan.segments):
        times = np.asarray(seg.times, float)
        positions = np.asarray(seg.positions, float)
        for t, q in zip(times, positions):
            if samples and np.array_equal(samples[-1][1], q):
                continue
            samples.append((float(t), q, i))
        is_event = seg.gripper is not None or seg.change is not None or seg.primitive == "wait" or seg.wait_s > 0
        if is_event:
            stops.add(len(samples) - 1)
            events.append((len(samples) - 1, i))
    stops.add(0)
    stops.add(len(samples) - 1)
    return samples, sorted(stops), events


def _deviation_limit(positions: np.ndarray, start: int, corridor_rad: float, block: int = 24) -> int:
    """The largest end index j > start (within ``positions``) such that every chord start -> j' <= j keeps the
    samples between within ``corridor_rad`` (L-infinity, after projecting on the chord) and meets them in the
    plan's order (their projections never move backwards along the chord: a motion out and back again is not
    one chord).
    Candidate ends are tested ``block`` at a time, in arrays.  A sample whose Euclidean distance from the chord is
    clearly inside the corridor (squared, with a relative allowance of 1e-6 for rounding, far above the formula's
    error) is inside in L-infinity too; the L-infinity distance is computed only for the candidates with a sample
    that test leaves open."""
    n = len(positions)
    a = positions[start]
    relative = positions[start + 1:] - a  # (n - start - 1, 6): every sample after the start, from it
    norms2 = np.einsum("mk,mk->m", relative, relative)
    sure_inside2 = corridor_rad * corridor_rad * (1.0 - 1e-6)
    j = start + 1
    while j + 1 < n:
        ends = np.arange(j + 1, min(n, j + 1 + block))
        d = relative[ends - start - 1]  # (B, 6)
        inner = relative[:ends[-1] - start - 1]  # (M, 6): every candidate's inner samples are a prefix
        length2 = np.einsum("bk,bk->b", d, d)
        count = ends - (start + 1)  # how many inner samples each candidate has
        inside = np.arange(len(inner))[:, None] < count[None, :]  # (M, B): inner sample m belongs to candidate b
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # a zero-length chord fails below
            dot = inner @ d.T  # (M, B)
            raw = dot / length2[None, :]
            lam = np.clip(raw, 0.0, 1.0)
            # |inner - lam d|^2, Euclidean (at least the L-infinity distance squared)
            euclid2 = norms2[:len(inner), None] - 2.0 * lam * dot + lam * lam * length2[None, :]
            open_ = inside & ~(euclid2 <= sure_inside2)
            columns = np.flatnonzero(open_.any(axis=0))
            deviation = np.zeros(len(ends))
            if len(columns):
                off = np.abs(inner[:, None, :] - lam[:, columns, None] * d[None, columns, :]).max(axis=2)  # (M, C)
                deviation[columns] = np.where(inside[:, columns], off, 0.0).max(axis=0)
            steps = np.diff(np.vstack([np.zeros((1, len(ends))), np.where(inside, raw, np.inf)]), axis=0)
            steps = np.where(inside, steps, np.inf)
            last = np.take_along_axis(raw, np.maximum(count - 1, 0)[None, :], axis=0)[0]
            back = np.minimum(steps.min(axis=0), 1.0 - last)
            backwards = (count > 1) & (back < -1e-9)
            beyond = np.where(inside, raw, -np.inf).max(axis=0) > 1.0 + 1e-9
        fails = (length2 <= 0.0) | (deviation > corridor_rad) | backwards | beyond
        if np.any(fails):
            return int(ends[int(np.argmax(fails))]) - 1
        j = int(ends[-1])
    return j


def sparse_points(plan: Plan, verifier, *, corridor_deg: float = DEFAULT_CORRIDOR_DEG, written=None,
                  written_width=None, memo=None) -> tuple[list[SparsePoint], ExecutedPath]:
    """The sparse points (module docstring) and the executed path they make (blends chosen).

    ``written``: a configuration (model rad, (6,) -> (6,)) as the text will hold them, written and read
    back (the exporter's rounding): the verifier's chords, grips and releases are checked between those, so that
    the check of the written text walks the very chords chosen here; ``written_width``: likewise a grip's opening
    (m -> m), the gripper closing to it as written; ``memo``: the verifier's
    :class:`~kitchen_planner.verification.verifier.MeasurementMemo` that check shares (its measurements of the same
    configuration in the same state are not repeated).  The corridor, times and speeds keep the plan's samples."""
    samples, stops, events = _runs(plan)
    labels = segment_labels(plan)
    corridor = math.radians(corridor_deg)
    times = np.array([s[0] for s in samples])
    positions = np.array([s[1] for s in samples])
    segments = [s[2] for s in samples]
    walked = positions if written is None else _Written(written, positions)
    event_at = {}
    for index, i in events:
        seg = plan.segments[i]
        if seg.gripper is not None:
            event_at.setdefault(index, []).append(GripEvent(index, seg.gripper, i, float(seg.times[0])))
    chosen = [0]
    walker = verifier.walker(labels, memo=memo)
    try:
        walker.start(walked[0], times[0], segments[0])
    except KitchenPlannerError as error:
        raise note_segment(error, segments[0])
    opens = sorted(k for k, es in event_at.items() for e in es if e.action == "open")

    def release_q(k: int):
        later = [x for x in opens if x >= k]
        return walked[later[0]] if later else None

    widths: dict[int, float] = {}

    def do_event(k: int, e: GripEvent) -> None:
        if e.action == "close" and written_width is not None:
            # the opening the text will command (the object's width between the fingers at the planned
            # configuration), closed to as written
            width = verifier.closing_width_m(walker, positions[k], labels[e.segment], e.time_s)
            walker.event(GripEvent(e.at_point, e.action, e.segment, e.time_s, written_width(width)), walked[k],
                         release_q(k))
            widths[e.segment] = width
            return
        walker.event(e, walked[k], release_q(k))
        widths[e.segment] = verifier.last_grip_width_m if e.action == "close" else verifier.model.finger_opening_m

    def do_events(k: int) -> None:
        for e in event_at.get(k, []):
            try:
                do_event(k, e)
            except KitchenPlannerError as error:
                raise note_segment(error, e.segment)

    # each refusal names the primitive it refuses (verification.path.refused_segment), as the verifier's own do: the
    # planner skips that task and plans the rest again (planner.plan_verified)
    do_events(0)
    for a_stop, b_stop in zip(stops[:-1], stops[1:]):
        i = a_stop
        while i < b_stop:
            limit = min(b_stop, i + 1 + _deviation_limit(positions[i:b_stop + 1], 0, corridor) - 1)
            try:
                j = _farthest_passing(walker, walked, times, segments, i, limit)
            except KitchenPlannerError as error:
                raise note_segment(error, segments[i + 1])
            try:
                walker.commit(walked[i], walked[j], times[i], times[j], segments[j])
            except KitchenPlannerError as error:
                raise note_segment(error, segments[j])
            chosen.append(j)
            i = j
        do_events(b_stop)
    # path with exact stops everywhere, then blends where the verifier's budget allows
    stop_set = set(stops)
    path_points = [PathPoint(walked[k], float(times[k]), segments[k]) for k in chosen]
    grip_events = []
    for n, k in enumerate(chosen):
        for e in event_at.get(k, []):
            grip_events.append(GripEvent(n, e.action, e.segment, e.time_s, widths.get(e.segment)))
    events_by_sample: dict[int, list[int]] = {}
    for index, i in events:
        events_by_sample.setdefault(index, []).append(i)
    exact = ExecutedPath(tuple(path_points), tuple(grip_events), labels)
    # the walker checked exactly these chords, with these events, as it chose them: its budgets are the exact path's
    budgets = verifier.blend_budgets(exact, walker.point_budget)
    points = []
    idle = idle_stretches(plan)
    for n, k in enumerate(chosen):
        blend = k not in stop_set and budgets[n] >= 0.0
        speed = 100 if n == 0 else speed_percent(
            positions[chosen[n - 1]], positions[k], moving_time_s(float(times[chosen[n - 1]]), float(times[k]), idle),
            verifier.model.v_max)
        here = tuple(events_by_sample.get(k, ()))
        points.append(SparsePoint(positions[k], float(times[k]), segments[k], blend, speed, here,
                                  tuple((i, widths[i]) for i in here if i in widths)))
    final = ExecutedPath(tuple(PathPoint(p.q, p.time_s, p.segment, p.blend) for p in points), tuple(grip_events), labels)
    return points, final


class _Written:
    """The plan's samples as written (``written`` of each row), computed for the samples asked for only."""

    def __init__(self, written, positions: np.ndarray):
        self._written, self._positions, self._rows = written, positions, {}

    def __getitem__(self, k: int) -> np.ndarray:
        row = self._rows.get(k)
        if row is None:
            row = self._rows[k] = np.asarray(self._written(self._positions[k]), float)
        return row


def _farthest_passing(walker, positions, times, segments, i: int, limit: int) -> int:
    """The farthest j in (i, limit] whose chord i -> j the verifier accepts (i + 1 must pass: it is the plan's own
    step; if it does not, the verifier's error is raised)."""
    def ok(j: int) -> bool:
        try:
            walker.try_chord(positions[i], positions[j], times[i], times[j], segments[j])
            return True
        except KitchenPlannerError:
            return False

    if ok(limit):
        return limit
    if limit == i + 1 or not ok(i + 1):
        walker.try_chord(positions[i], positions[i + 1], times[i], times[i + 1], segments[i + 1])  # raises
        return i + 1
    good, bad = i + 1, limit
    while bad - good > 1:
        mid = (good + bad) // 2
        if ok(mid):
            good = mid
        else:
            bad = mid
    return good
