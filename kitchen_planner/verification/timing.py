"""Timing checks on timed joint samples: velocity, acceleration and jerk within the joint limits.

Finite differences of the samples (any spacing): velocity between consecutive samples, acceleration between
consecutive velocities, jerk between consecutive accelerations.  Velocity and acceleration may exceed their limits
by the relative ``limit_tolerance`` only (float rounding, 1e-6 by default): the finite differences of a
trajectory within its limits are within them at any spacing (:mod:`kitchen_planner.verification.verifier`, E732).  The first violation raises ExportError naming
step, primitive and time (E732 velocity, E733 acceleration, E734 jerk).  Times s, angles rad.
"""

from __future__ import annotations

from typing import Callable

import numpy as np

from kitchen_planner.errors import ExportError


def _largest_share(values: np.ndarray, limits) -> tuple[float, int, int]:
    """The largest |value| / limit over samples x joints, and where it is (sample, joint)."""
    ratio = np.abs(values) / np.asarray(limits)[None, :]
    k, j = np.unravel_index(int(np.argmax(ratio)), ratio.shape)
    return float(ratio[k, j]), int(k), int(j)


def check_timed_samples(times: np.ndarray, positions: np.ndarray, v_max: np.ndarray, a_max: np.ndarray, *,
                        settings=None, label: Callable[[float], str] = lambda t: f"t={t:.2f} s",
                        what: str = "the trajectory") -> dict[str, float]:
    """Check one stretch of timed samples; returns the peaks as fractions of the limits (and jerk rad/s^3)."""
    from kitchen_planner.verification.verifier import VerifierSettings

    s = settings or VerifierSettings()
    t = np.asarray(times, float)
    q = np.asarray(positions, float)
    peaks = {"velocity": 0.0, "acceleration": 0.0, "jerk": 0.0}
    if len(t) < 2:
        return peaks
    dt = np.diff(t)
    v = np.diff(q, axis=0) / dt[:, None]
    peaks["velocity"], k, j = _largest_share(v, v_max)
    if peaks["velocity"] > 1.0 + s.limit_tolerance:
        raise ExportError(f"{label(float(t[k]))}: {what} moves joint{j + 1} at {abs(v[k, j]):.3f} rad/s, over its "
                          f"limit {v_max[j]:.3f} rad/s", code="E732")
    if len(t) < 3:
        return peaks
    mid = 0.5 * (t[1:] + t[:-1])
    a = np.diff(v, axis=0) / np.diff(mid)[:, None]
    peaks["acceleration"], k, j = _largest_share(a, a_max)
    if peaks["acceleration"] > 1.0 + s.limit_tolerance:
        raise ExportError(f"{label(float(t[k + 1]))}: {what} accelerates joint{j + 1} at {abs(a[k, j]):.2f} rad/s^2, "
                          f"over its limit {a_max[j]:.2f} rad/s^2", code="E733")
    if len(t) < 4:
        return peaks
    mid2 = 0.5 * (mid[1:] + mid[:-1])
    jerk = np.diff(a, axis=0) / np.diff(mid2)[:, None]
    peaks["jerk"] = float(np.abs(jerk).max())
    if peaks["jerk"] > s.jerk_limit:
        k, j = np.unravel_index(int(np.argmax(np.abs(jerk))), jerk.shape)
        raise ExportError(f"{label(float(t[k + 2]))}: {what} changes joint{j + 1}'s acceleration at "
                          f"{abs(jerk[k, j]):.0f} rad/s^3, over the jerk limit {s.jerk_limit:g} rad/s^3", code="E734")
    return peaks
