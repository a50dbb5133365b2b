"""The plan's timed trajectory as a smooth function of time, for the 8 ms stream.

The plan stores Toppra's (or the trapezoidal profile's) timed samples.  Each motion segment starts and ends at
rest, so it is rebuilt as a clamped cubic spline through its samples (zero velocity at both ends, continuous
velocity and acceleration inside): positions are the plan's at every sample, velocity and acceleration those of a
twice-differentiable curve instead of the steps that linear interpolation makes.  A spline may bulge past its
samples between them; where that would carry a joint past its range (samples at a joint limit), the segment is
rebuilt with monotone (Fritsch-Carlson) slopes instead, a C1 cubic that never leaves the range of the two samples
it joins.  Where the curve's acceleration or velocity would exceed ``headroom`` (98 %) of the joint limits, that
segment is slowed uniformly by the smallest factor that brings it back inside (velocity scales with 1/k,
acceleration with 1/k^2), and everything after it is shifted by the added time.

The peaks are exact, not probed (:meth:`_Piece.peaks`): on each interval the curve is a cubic, its acceleration
linear (extremes at the ends) and its velocity quadratic (extremes at the ends or where the acceleration crosses
zero).  So the rebuilt trajectory stays within the headroom everywhere, and the finite differences of any samples
of it (the 8 ms stream) do too: a difference quotient is a mean of the velocity, a second difference a mean of
the acceleration (true for C1 curves whose acceleration jumps, too).  The 2 % left covers rounding the stream to
6 decimals of a degree (at 8 ms at most 5.5e-4 rad/s^2 of acceleration).  :class:`TimedTrajectory` records each
segment's start and stretch so that the stream and the job file can say so.  Times s, angles rad.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from kitchen_planner.types import Plan


def _clamped_cubic(t: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Second derivatives (n, m) of the cubic spline through (t, y) with zero slope at both ends."""
    n = len(t)
    h = np.diff(t)
    A = np.zeros((n, n))
    r = np.zeros((n, y.shape[1]))
    A[0, 0], A[0, 1] = 2 * h[0], h[0]
    r[0] = 6 * ((y[1] - y[0]) / h[0])
    A[-1, -2], A[-1, -1] = h[-1], 2 * h[-1]
    r[-1] = 6 * (-(y[-1] - y[-2]) / h[-1])
    for i in range(1, n - 1):
        A[i, i - 1], A[i, i], A[i, i + 1] = h[i - 1], 2 * (h[i - 1] + h[i]), h[i]
        r[i] = 6 * ((y[i + 1] - y[i]) / h[i] - (y[i] - y[i - 1]) / h[i - 1])
    return np.linalg.solve(A, r)


def spline_slopes(t: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Velocities (n, m) at the knots of the clamped cubic spline through (t, y) (zero at both ends)."""
    m = _clamped_cubic(t, y)
    h = np.diff(t)[:, None]
    secant = np.diff(y, axis=0) / h
    slopes = np.empty_like(y, dtype=float)
    slopes[:-1] = secant - h * (2 * m[:-1] + m[1:]) / 6
    slopes[-1] = secant[-1] + h[-1] * (m[-2] + 2 * m[-1]) / 6
    slopes[0] = slopes[-1] = 0.0
    return slopes


def monotone_slopes(t: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Fritsch-Carlson velocities (n, m) at the knots, zero at both ends and at every local extremum: the cubic
    Hermite curve through (t, y) with them stays between the two samples of each interval."""
    h = np.diff(t)[:, None]
    secant = np.diff(y, axis=0) / h
    slopes = np.zeros_like(y, dtype=float)
    if len(t) > 2:
        d0, d1 = secant[:-1], secant[1:]
        w1 = 2 * h[1:] + h[:-1]
        w2 = h[1:] + 2 * h[:-1]
        same = d0 * d1 > 0
        safe0 = np.where(same, d0, 1.0)
        safe1 = np.where(same, d1, 1.0)
        slopes[1:-1] = np.where(same, (w1 + w2) / (w1 / safe0 + w2 / safe1), 0.0)
    return slopes


@dataclass(frozen=True, eq=False)
class _Piece:
    """One segment's curve: the cubic Hermite interpolant of positions and velocities at the knots."""

    t0: float  # start on the stretched time line (s)
    knots: np.ndarray  # sample times from the segment start, stretched (s)
    values: np.ndarray  # (n, 6) rad
    slopes: np.ndarray  # (n, 6) rad/s
    stretch: float

    @property
    def t1(self) -> float:
        return self.t0 + float(self.knots[-1])

    def stretched(self, factor: float) -> "_Piece":
        """The same path ``factor`` times slower (velocities / factor, accelerations / factor^2)."""
        return _Piece(self.t0, self.knots * factor, self.values, self.slopes / factor, self.stretch * factor)

    def _ends(self):
        h = np.diff(self.knots)[:, None]
        y0, y1, v0, v1 = self.values[:-1], self.values[1:], self.slopes[:-1], self.slopes[1:]
        a0 = (6 * (y1 - y0) - h * (4 * v0 + 2 * v1)) / h ** 2
        a1 = (-6 * (y1 - y0) + h * (2 * v0 + 4 * v1)) / h ** 2
        return h, y0, v0, a0, a1

    def peaks(self) -> tuple[np.ndarray, np.ndarray]:
        """(largest |velocity|, largest |acceleration|) per joint over the whole piece (rad/s, rad/s^2), exact."""
        h, _, v0, a0, a1 = self._ends()
        crossing = a0 * a1 < 0
        x = np.where(crossing, h * a0 / np.where(crossing, a0 - a1, 1.0), 0.0)
        v_inside = v0 + a0 * x + (a1 - a0) * x ** 2 / (2 * h)
        velocity = np.max(np.abs(np.vstack([self.slopes, np.where(crossing, v_inside, 0.0)])), axis=0)
        return velocity, np.max(np.abs(np.vstack([a0, a1])), axis=0)

    def extent(self) -> tuple[np.ndarray, np.ndarray]:
        """(smallest, largest) position per joint over the whole piece (rad), exact: the samples and the cubic's
        turning points inside the intervals (where the quadratic velocity is zero)."""
        h, y0, v0, a0, a1 = self._ends()
        lowest, highest = self.values.min(axis=0), self.values.max(axis=0)
        c2 = (a1 - a0) / (2 * h)  # v(x) = v0 + a0 x + c2 x^2
        for sign in (-1.0, 1.0):
            disc = a0 ** 2 - 4 * c2 * v0
            root = np.sqrt(np.maximum(disc, 0.0))
            with np.errstate(divide="ignore", invalid="ignore"):
                x = np.where(np.abs(c2) > 1e-300, (-a0 + sign * root) / (2 * c2),
                             np.where(np.abs(a0) > 1e-300, -v0 / a0, -1.0))
            inside = (disc >= 0) & (x > 0) & (x < h)
            x = np.where(inside, x, 0.0)
            y = y0 + v0 * x + a0 * x ** 2 / 2 + (a1 - a0) * x ** 3 / (6 * h)
            lowest = np.minimum(lowest, np.where(inside, y, np.inf).min(axis=0))
            highest = np.maximum(highest, np.where(inside, y, -np.inf).max(axis=0))
        return lowest, highest

    def evaluate(self, t: np.ndarray, derivative: int = 0) -> np.ndarray:
        x = np.clip(np.asarray(t, float) - self.t0, 0.0, float(self.knots[-1]))
        i = np.clip(np.searchsorted(self.knots, x, side="right") - 1, 0, len(self.knots) - 2)
        h = (self.knots[i + 1] - self.knots[i])[:, None]
        u = (x - self.knots[i])[:, None]
        y0, y1, v0, v1 = self.values[i], self.values[i + 1], self.slopes[i], self.slopes[i + 1]
        a0 = (6 * (y1 - y0) - h * (4 * v0 + 2 * v1)) / h ** 2
        a1 = (-6 * (y1 - y0) + h * (2 * v0 + 4 * v1)) / h ** 2
        if derivative == 0:
            return y0 + v0 * u + a0 * u ** 2 / 2 + (a1 - a0) * u ** 3 / (6 * h)
        if derivative == 1:
            return v0 + a0 * u + (a1 - a0) * u ** 2 / (2 * h)
        return a0 + (a1 - a0) * u / h


@dataclass(frozen=True, eq=False)
class TimedTrajectory:
    """The whole plan on one time line (s): motion pieces, holds between them, total duration."""

    pieces: tuple[_Piece, ...]
    holds: tuple[tuple[float, np.ndarray], ...]  # (start time, configuration) of every stretch at rest
    start_s: float
    end_s: float
    added_s: float  # time added by slowing segments down (s)
    segment_starts: tuple[float, ...] = ()  # each plan segment's start on this time line (s)

    def positions(self, times: np.ndarray) -> np.ndarray:
        times = np.asarray(times, float)
        out = np.empty((len(times), 6))
        hold_times = np.array([h[0] for h in self.holds])
        index = np.clip(np.searchsorted(hold_times, times, side="right") - 1, 0, len(self.holds) - 1)
        held = np.array([h[1] for h in self.holds])
        out[:] = held[index]
        for piece in self.pieces:
            inside = (times >= piece.t0) & (times <= piece.t1)
            if np.any(inside):
                out[inside] = piece.evaluate(times[inside])
        return out


#: How far (rad) a rebuilt curve may pass a joint limit: what the verifier's position check allows.
RANGE_TOLERANCE_RAD = 1e-7


def timed_trajectory(plan: Plan, v_max: np.ndarray, a_max: np.ndarray, *, headroom: float = 0.98,
                     q_lower: np.ndarray | None = None, q_upper: np.ndarray | None = None) -> TimedTrajectory:
    """Rebuild ``plan``'s timing as splines within ``headroom`` of the velocity and acceleration limits (and, when
    given, within the joint range [q_lower, q_upper] rad: monotone slopes where a spline would leave it)."""
    v_lim = np.asarray(v_max, float) * headroom
    a_lim = np.asarray(a_max, float) * headroom
    pieces: list[_Piece] = []
    holds: list[tuple[float, np.ndarray]] = []
    shift = 0.0
    first = float(plan.segments[0].times[0])
    previous_end = first
    starts = []
    for seg in plan.segments:
        times = np.asarray(seg.times, float)
        positions = np.asarray(seg.positions, float)
        start = float(times[0]) + shift
        starts.append(start)
        if len(times) < 2:
            holds.append((start, positions[-1].copy()))
            continue
        knots = times - times[0]
        piece = _Piece(start, knots, positions, spline_slopes(knots, positions), 1.0)
        if q_lower is not None and q_upper is not None:
            lowest, highest = piece.extent()
            if np.any(lowest < q_lower - RANGE_TOLERANCE_RAD) or np.any(highest > q_upper + RANGE_TOLERANCE_RAD):
                piece = _Piece(start, knots, positions, monotone_slopes(knots, positions), 1.0)
        velocity, acceleration = piece.peaks()
        stretch = max(1.0, float(np.max(velocity / v_lim)), math.sqrt(float(np.max(acceleration / a_lim))))
        if stretch > 1.0:
            piece = piece.stretched(stretch)
            shift += float(piece.knots[-1]) - float(times[-1] - times[0])
        pieces.append(piece)
        holds.append((piece.t1, positions[-1].copy()))
        previous_end = piece.t1
    end = max(previous_end, holds[-1][0])
    holds.insert(0, (first, np.asarray(plan.segments[0].positions[0], float).copy()))
    holds.sort(key=lambda h: h[0])
    return TimedTrajectory(tuple(pieces), tuple(holds), first, end, shift, tuple(starts))
