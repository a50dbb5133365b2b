"""Velocity and acceleration within the limits exactly: the verifier's tolerance is float rounding (1e-6
relative), the finite differences of an exactly limited profile pass at any sample spacing, and the 8 ms stream
of a plan whose samples are over the limits is slowed until its rows are within them (docs/joint-conventions.md)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from kitchen_planner.errors import ExportError
from kitchen_planner.export import load_joint_map, write_joint_stream
from kitchen_planner.export.timing import _Piece, monotone_slopes, spline_slopes, timed_trajectory
from kitchen_planner.types import Plan
from kitchen_planner.verification import VerifierSettings, check_timed_samples
from test_verify import HIGH_LEFT, HIGH_RIGHT, HOME, JOINTS, segment, timed

V_MAX = np.full(6, 1.0)
A_MAX = np.full(6, 2.0)


def trapezoid(distance: float, v: float, a: float, times: np.ndarray) -> np.ndarray:
    """Joint 1's position (rad) at ``times`` of a rest-to-rest move of ``distance`` with cruise v, ramps a."""
    ramp = v / a
    if a * ramp ** 2 >= distance:
        ramp, v = math.sqrt(distance / a), math.sqrt(distance * a)
    cruise = (distance - a * ramp ** 2) / v
    total = 2 * ramp + cruise
    t = np.clip(times, 0.0, total)
    s = np.where(t < ramp, 0.5 * a * t ** 2,
                 np.where(t < ramp + cruise, 0.5 * a * ramp ** 2 + v * (t - ramp),
                          distance - 0.5 * a * (total - t) ** 2))
    q = np.zeros((len(times), 6))
    q[:, 0] = s
    return q


def random_times(total: float, n: int, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    return np.sort(np.r_[0.0, rng.uniform(0.0, total, n - 2), total])


def test_the_tolerance_is_float_rounding_not_a_percentage():
    assert VerifierSettings().limit_tolerance <= 1e-6


@pytest.mark.parametrize("seed", range(5))
def test_a_profile_at_the_limits_passes_at_any_sample_spacing(seed):
    times = random_times(3.0, 120, seed)
    peaks = check_timed_samples(times, trapezoid(2.0, 1.0, 2.0, times), V_MAX, A_MAX)
    assert peaks["velocity"] <= 1.0 + 1e-9 and peaks["acceleration"] <= 1.0 + 1e-9


def test_one_percent_over_the_acceleration_limit_is_refused():
    times = np.linspace(0.0, 3.0, 301)
    with pytest.raises(ExportError) as error:
        check_timed_samples(times, trapezoid(2.0, 0.9, 2.0 * 1.01, times), V_MAX, A_MAX)
    assert error.value.code == "E733"


def test_one_percent_over_the_velocity_limit_is_refused():
    times = np.linspace(0.0, 3.0, 301)
    with pytest.raises(ExportError) as error:
        check_timed_samples(times, trapezoid(2.0, 1.01, 1.8, times), V_MAX, A_MAX)
    assert error.value.code == "E732"


def test_spline_peaks_are_exact():
    """The rebuilt trajectory's peaks are the spline's own maxima, not probes that may miss them."""
    rng = np.random.default_rng(0)
    for _ in range(40):
        n = int(rng.integers(3, 10))
        knots = np.r_[0.0, np.cumsum(rng.uniform(0.02, 0.3, n - 1))]
        values = np.cumsum(rng.normal(0.0, 0.1, (n, 6)), axis=0)
        for slopes in (spline_slopes, monotone_slopes):
            piece = _Piece(0.0, knots, values, slopes(knots, values), 1.0)
            assert np.allclose(piece.evaluate(knots), values) and np.allclose(piece.evaluate(knots[[0, -1]], 1), 0)
            velocity, acceleration = piece.peaks()
            lowest, highest = piece.extent()
            t = np.linspace(0.0, knots[-1], 20001)
            dense_q = piece.evaluate(t)
            dense_v = np.max(np.abs(piece.evaluate(t, 1)), axis=0)
            dense_a = np.max(np.abs(piece.evaluate(t, 2)), axis=0)
            assert np.all(dense_v <= velocity * (1 + 1e-9)) and np.all(dense_v >= velocity * (1 - 2e-3))
            assert np.all(dense_a <= acceleration * (1 + 1e-9)) and np.all(dense_a >= acceleration * (1 - 1e-2))
            assert np.all(dense_q.min(axis=0) >= lowest - 1e-12) and np.all(dense_q.max(axis=0) <= highest + 1e-12)
            assert np.allclose(dense_q.min(axis=0), lowest, atol=1e-6) and np.allclose(
                dense_q.max(axis=0), highest, atol=1e-6)
        # the monotone curve never leaves the samples' range
        assert np.all(lowest >= values.min(axis=0) - 1e-12) and np.all(highest <= values.max(axis=0) + 1e-12)


def test_the_stream_stays_inside_the_joint_range_at_a_limit():
    """Samples that rise to a joint limit and stay there: a spline through them bulges past it; the stream's curve
    does not."""
    t = np.linspace(0.0, 1.0, 11)
    q = np.zeros((11, 6))
    q[:, 3] = np.minimum(2.7925, np.linspace(2.6, 2.85, 11))
    plan = Plan("test", "default", JOINTS, (segment("move", t, q),))
    upper = np.full(6, 2.7925)
    bulging = timed_trajectory(plan, V_MAX * 10, A_MAX * 10)
    assert bulging.positions(np.linspace(0.0, 1.0, 5001))[:, 3].max() > 2.7925 + 1e-5
    inside = timed_trajectory(plan, V_MAX * 10, A_MAX * 10, q_lower=-upper, q_upper=upper)
    assert inside.positions(np.linspace(0.0, 1.0, 5001))[:, 3].max() <= 2.7925 + 1e-12


def test_the_stream_of_a_plan_over_its_limits_is_within_them(tmp_path):
    """A plan whose samples move 20 % over the velocity and acceleration limits: its 8 ms stream, read back from
    the file, is within the limits themselves."""
    segments = [segment("home", [0.0], [HOME], step=0, operation="home")]
    q, t = HOME, 0.0
    for target in (HIGH_LEFT, HIGH_RIGHT):
        times, positions = timed(q, target, t, fraction=1.2)
        segments.append(segment("move", times, positions))
        q, t = positions[-1], float(times[-1])
    plan = Plan("test", "default", JOINTS, tuple(segments))
    with pytest.raises(ExportError):
        check_timed_samples(segments[1].times, segments[1].positions, V_MAX, A_MAX)  # the samples are over
    lines = write_joint_stream(plan, tmp_path / "s.csv", verify=False).read_text().splitlines()[1:]
    table = np.array([[float(v) for v in line.split(",")] for line in lines])
    q = load_joint_map().to_model_rad(table[:, 1:], JOINTS)
    velocity = np.diff(q, axis=0) / np.diff(table[:, 0])[:, None]
    acceleration = np.diff(velocity, axis=0) / np.diff(table[:, 0])[1:, None]
    assert np.abs(velocity).max() <= 1.0
    assert np.abs(acceleration).max() <= 2.0
    assert np.abs(acceleration).max() > 1.5  # slowed just enough, not to a crawl
