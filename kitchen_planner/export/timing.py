"""The plan's timed trajectory as a smooth function of time, for the 8 ms stream.

The plan stores Toppra's (or the trapezoidal profile's) timed samples.  Each motion segment starts and ends at
rest, so it is rebuilt as a clamped cubic spline through its samples (zero velocity at both ends, continuous
velocity and acceleration inside): positions are the plan's at every sample, velocity and acceleration those of a
twice-differentiable curve instead of the steps that linear interpolation makes.  Where the spline's
acceleration or velocity would exceed ``headroom`` (98 %) of the joint limits, that segment is slowed uniformly
by the smallest factor that brings it back inside (velocity scales with 1/k, acceleration with 1/k^2), and
everything after it is shifted by the added time.  The peaks are exact, not probed: a cubic spline's
acceleration is linear between knots (its extremes are at knots) and its velocity quadratic (extremes at knots
or where the acceleration crosses zero), :meth:`_Piece.peaks`.  So the rebuilt trajectory stays within the
headroom everywhere, and the finite differences of any samples of it (the 8 ms stream) do too: a difference
quotient is a mean of the velocity, a second difference a mean of the acceleration.  The 2 % left covers
rounding the stream to 6 decimals of a degree (at 8 ms at most 5.5e-4 rad/s^2 of acceleration); :class:`TimedTrajectory` records each segment's start and stretch so that the stream
and the job file can say so.  Times s, angles rad.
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


@dataclass(frozen=True, eq=False)
class _Piece:
    t0: float  # start on the stretched time line (s)
    knots: np.ndarray  # sample times from the segment start, stretched (s)
    values: np.ndarray  # (n, 6) rad
    second: np.ndarray  # (n, 6) rad/s^2
    stretch: float

    @property
    def t1(self) -> float:
        return self.t0 + float(self.knots[-1])

    def peaks(self) -> tuple[np.ndarray, np.ndarray]:
        """(largest |velocity|, largest |acceleration|) per joint over the whole piece (rad/s, rad/s^2), exact."""
        h = np.diff(self.knots)[:, None]
        m0, m1 = self.second[:-1], self.second[1:]
        y0, y1 = self.values[:-1], self.values[1:]
        slope = (y1 - y0) / h
        v_start = slope - h * (2 * m0 + m1) / 6
        v_end = slope + h * (m0 + 2 * m1) / 6
        # inside an interval the velocity is extreme where the (linear) acceleration a m0 + b m1 is zero
        crossing = (m0 * m1) < 0
        b = np.where(crossing, m0 / np.where(crossing, m0 - m1, 1.0), 0.0)
        a = 1.0 - b
        v_inside = slope + (-(3 * a ** 2 - 1) * m0 + (3 * b ** 2 - 1) * m1) * h / 6
        velocity = np.max(np.abs(np.vstack([v_start, v_end, np.where(crossing, v_inside, 0.0)])), axis=0)
        return velocity, np.max(np.abs(self.second), axis=0)

    def evaluate(self, t: np.ndarray, derivative: int = 0) -> np.ndarray:
        x = np.clip(np.asarray(t, float) - self.t0, 0.0, float(self.knots[-1]))
        i = np.clip(np.searchsorted(self.knots, x, side="right") - 1, 0, len(self.knots) - 2)
        h = (self.knots[i + 1] - self.knots[i])[:, None]
        a = (self.knots[i + 1][:, None] - x[:, None]) / h
        b = (x[:, None] - self.knots[i][:, None]) / h
        y0, y1, m0, m1 = self.values[i], self.values[i + 1], self.second[i], self.second[i + 1]
        if derivative == 0:
            return a * y0 + b * y1 + ((a ** 3 - a) * m0 + (b ** 3 - b) * m1) * h ** 2 / 6
        if derivative == 1:
            return (y1 - y0) / h + (-(3 * a ** 2 - 1) * m0 + (3 * b ** 2 - 1) * m1) * h / 6
        return a * m0 + b * m1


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


def timed_trajectory(plan: Plan, v_max: np.ndarray, a_max: np.ndarray, *, headroom: float = 0.98) -> TimedTrajectory:
    """Rebuild ``plan``'s timing as splines within ``headroom`` of the velocity and acceleration limits."""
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
        second = _clamped_cubic(knots, positions)
        piece = _Piece(start, knots, positions, second, 1.0)
        velocity, acceleration = piece.peaks()
        stretch = max(1.0, float(np.max(velocity / v_lim)), math.sqrt(float(np.max(acceleration / a_lim))))
        if stretch > 1.0:
            knots = knots * stretch
            piece = _Piece(start, knots, positions, _clamped_cubic(knots, positions), stretch)
            shift += float(knots[-1]) - float(times[-1] - times[0])
        pieces.append(piece)
        holds.append((piece.t1, positions[-1].copy()))
        previous_end = piece.t1
    end = max(previous_end, holds[-1][0])
    holds.insert(0, (first, np.asarray(plan.segments[0].positions[0], float).copy()))
    holds.sort(key=lambda h: h[0])
    return TimedTrajectory(tuple(pieces), tuple(holds), first, end, shift, tuple(starts))
