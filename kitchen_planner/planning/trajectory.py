"""Joint-space paths between key poses and their timing.

- :func:`optimise_path`: a path from q0 to q1 where the straight joint line is
  not free: OMPL RRT-Connect's simplified polyline, with
  KinematicTrajectoryOptimization (minimum-distance constraints at path points,
  every pair at its bound: clearance.py) first for a constrained transit and as
  the retry;
- :func:`rrt_connect_path`: OMPL RRT-Connect with the scene's collision checker
  (and an optional extra test, e.g. an upright held container) as validity
  checker, simplified (the retry guess and the benchmark baseline); it explores
  at ``rrt_step_rad`` and its path is checked at ``check_step_rad``;
- :func:`retime_toppra`: time-optimal retiming within joint velocity and
  acceleration limits (Toppra), sampled densely;
- :func:`straight_segment`: a short straight joint-space motion with the
  time-optimal trapezoidal profile under the same limits (what Toppra gives on
  a straight path), for approaches, lifts and mixing circles;
- :func:`first_collision` / :func:`collision_free`: dense collision check (no
  two checked configurations more than ``max_step_rad`` apart); collision_free
  measures some configurations and proves the rest by a swept bound
  (planning/sweep.py: the same verdict), else batches Drake's
  ``CheckConfigsCollisionFree``.

Deterministic: every budget is a count (SNOPT's major iterations, RRT-Connect's
iterations, OMPL's seed), never a wall-clock time, so the same input gives the
same path however loaded the machine is; a move's optional ``deadline`` (the planner's budget, on
ik.budget_clock: CPU time) only ends a search that would otherwise run for minutes (E607).

All angles rad, times s, distances m.
"""

from __future__ import annotations

import dataclasses
import logging
import math
from dataclasses import dataclass

import numpy as np
from pydrake.common import Parallelism
from pydrake.multibody.optimization import CalcGridPointsOptions, Toppra
from pydrake.planning import KinematicTrajectoryOptimization
from pydrake.solvers import SnoptSolver, Solve, SolverOptions
from pydrake.math import BsplineBasis, KnotVectorType
from pydrake.trajectories import BsplineTrajectory, PathParameterizedTrajectory

from kitchen_planner.errors import PlanningError
from kitchen_planner.planning.clearance import DEFAULT_CLEARANCE, Clearance, distance_constraint
from kitchen_planner.planning.ik import budget_clock, geometry_query_failed, past, stop_at
from kitchen_planner.planning.sweep import swept_checker

#: Code of a path that was not found within its move's budget (as ik.BUDGET_CODE).
BUDGET_CODE = "E607"


@dataclass(frozen=True)
class TrajectoryOptions:
    """Settings of path optimisation and retiming."""

    num_control_points: int = 10
    spline_order: int = 4
    collision_points: int = 25
    clearance: Clearance = DEFAULT_CLEARANCE
    #: Paths are re-checked with no two configurations more than this apart (rad): a 1 deg step moves the far
    #: end of a held turner about 10 mm, which the verifier's swept check sees and sampled checks miss.
    check_step_rad: float = math.radians(0.25)
    min_distance_floor_m: float = 0.0015  # lowest clearance bound used when an end is closer than min_distance_m
    max_duration_s: float = 30.0
    #: KinematicTrajectoryOptimization from the straight guess before RRT-Connect (slower: most of its cost is in
    #: solves that fail), and from the RRT-Connect guess when its smoothed path collides.
    optimise_first: bool = False
    optimise_rrt_guess: bool = False
    perturbed_restarts: int = 0  # KTO guesses with perturbed control points after the straight one (before RRT)
    perturbation_rad: float = 0.3
    #: RRT-Connect's budget: iterations of its loop (a count, not a time limit: deterministic under any load).
    rrt_max_iterations: int = 20000
    #: RRT-Connect explores and shortcuts with its edges checked this far apart (rad); what is made of its path is
    #: checked at ``check_step_rad`` like every path, and the planner explores again at ``check_step_rad`` when
    #: neither the smoothed path nor the polyline passes.
    rrt_step_rad: float = math.radians(1.0)
    solver_major_iterations: int = 100  # SNOPT's cap for one trajectory optimisation (an iteration cap, not a
    # time limit, so that results stay deterministic)
    smoothing_spacing_rad: float = 0.05  # control points of the smoothed RRT-Connect path at most this far apart
    velocity_scale: float = 0.95  # retime within this fraction of the joint velocity limits
    acceleration_scale: float = 0.95
    sample_step_rad: float = math.radians(0.5)  # stored samples: at most this joint motion apart
    sample_period_s: float = 0.05  # and at most this far apart in time


@dataclass(frozen=True, eq=False)
class PathResult:
    """A path found between two configurations: the trajectory (Drake) and how it was found."""

    path: object  # pydrake Trajectory with values (6,) over [start_time, end_time]; None for "rrt-path"
    method: str  # "kto", "kto-perturbed", "rrt-smooth", "kto-rrt", "rrt-path"
    attempts: int
    #: "rrt-path": the checked RRT-Connect polyline (K x 6), joined straight; "rrt-smooth": the same polyline, the
    #: fallback (to check with check_polyline) when the smoothed path's samples do not pass
    waypoints: np.ndarray | None = None


def _straight_guess(q0, q1, n):
    return np.linspace(q0, q1, n).T


def _kto(scene, q0, q1, guess_points: np.ndarray, options: TrajectoryOptions, n_collision: int,
         extra_path_constraint=None, deadline: float | None = None):
    plant = scene.plant
    n = plant.num_positions()
    trajopt = KinematicTrajectoryOptimization(n, guess_points.shape[1], options.spline_order, 1.0)
    prog = trajopt.get_mutable_prog()
    trajopt.AddDurationCost(1.0)
    trajopt.AddPathLengthCost(1.0)
    trajopt.AddPositionBounds(scene.q_lower, scene.q_upper)
    trajopt.AddVelocityBounds(-np.asarray(scene.v_max), np.asarray(scene.v_max))
    trajopt.AddDurationConstraint(0.2, options.max_duration_s)
    for s, q in ((0.0, q0), (1.0, q1)):
        binding = trajopt.AddPathPositionConstraint(q, q, s)
        binding.evaluator().set_description("start configuration" if s == 0.0 else "goal configuration")
        binding = trajopt.AddPathVelocityConstraint(np.zeros(n), np.zeros(n), s)
        binding.evaluator().set_description("rest at start" if s == 0.0 else "rest at goal")
    named = []  # (s, constraint) with our descriptions, to name violations after a failure
    for k, s in enumerate(np.linspace(0.0, 1.0, n_collision)):
        constraint = distance_constraint(scene, options.clearance)  # each pair at its bound (clearance.py)
        constraint.set_description(f"clearance: every pair at its bound at s={s:.2f}")
        trajopt.AddPathPositionConstraint(constraint, s)
        named.append((s, constraint))
        if extra_path_constraint is not None:
            trajopt.AddPathPositionConstraint(extra_path_constraint[0], s)
            named.append((s, extra_path_constraint[0]))
    initial = BsplineTrajectory(trajopt.basis(), guess_points)
    trajopt.SetInitialGuess(initial)
    solver_options = SolverOptions()
    solver_options.SetOption(SnoptSolver.id(), "Major iterations limit", int(options.solver_major_iterations))
    stop_at(prog, deadline)  # one solve can run for minutes in a crowded scene: it stops at the move's deadline
    try:
        result = Solve(prog, None, solver_options)
    except RuntimeError as error:
        if past(deadline) or geometry_query_failed(error):
            return trajopt, prog, None, named
        raise
    return trajopt, prog, result, named


def _violations(trajopt, result, named, prog) -> list[str]:
    """Descriptions of our path constraints violated by the (failed) solution, else the solver's names."""
    names = []
    try:
        path = trajopt.ReconstructTrajectory(result)
        for s, constraint in named:
            q = path.value(path.start_time() + s * (path.end_time() - path.start_time())).ravel()
            if not constraint.CheckSatisfied(q, 1e-4):
                names.append(constraint.get_description().split(" at s=")[0])
    except Exception:  # pragma: no cover - a solution that cannot be reconstructed
        names = []
    if not names:
        names = [n.split("[")[0] for n in result.GetInfeasibleConstraintNames(prog)]
    return sorted(set(names))


def _fit_guess(waypoints: np.ndarray, num_control_points: int) -> np.ndarray:
    """Control points (6 x N) along a piecewise-linear path through ``waypoints`` (K x 6), by arc length."""
    waypoints = np.asarray(waypoints, float)
    lengths = np.r_[0.0, np.cumsum(np.linalg.norm(np.diff(waypoints, axis=0), axis=1))]
    if lengths[-1] <= 0.0:
        return np.repeat(waypoints[:1].T, num_control_points, axis=1)
    samples = np.linspace(0.0, lengths[-1], num_control_points)
    columns = [np.array([np.interp(s, lengths, waypoints[:, j]) for j in range(waypoints.shape[1])])
               for s in samples]
    return np.array(columns).T


def optimise_path(scene, q0, q1, rng: np.random.Generator, options: TrajectoryOptions = TrajectoryOptions(),
                  *, checker=None, label: str = "", extra_path_constraint=None, extra_check=None,
                  extra_valid=None, deadline: float | None = None) -> PathResult:
    """A collision-free path from q0 to q1 (rad) when the straight joint line is not, with the retry policy.

    With ``options.optimise_first``, and always for a transit with an extra
    constraint (``extra_valid`` and ``extra_path_constraint``: an upright held
    container, a thin valid set that uniform sampling rarely hits),
    KinematicTrajectoryOptimization from the straight-line guess (then
    ``options.perturbed_restarts`` perturbed guesses) comes first.  Then RRT-Connect (``extra_valid(q) -> bool`` part of its
    validity check): its simplified polyline ("rrt-path", joined by straight moves at rest), explored at
    ``rrt_step_rad`` and, when the polyline fails the dense check, again at ``check_step_rad``.  With
    ``options.optimise_rrt_guess``, the polyline smoothed into a B-spline whose control points follow it comes
    first ("rrt-smooth", retimed by Toppra), then trajectory optimisation from the RRT-Connect guess ("kto-rrt"),
    then the polyline.  When RRT-Connect finds no path within its
    budget (a thin valid set: an upright held container), optimisation from the
    straight guess, then from an RRT-Connect path that ignores ``extra_valid``
    (the optimisation keeps the constraint).  Every candidate is re-checked densely with
    ``checker`` (the scene's collision checker) and ``extra_check(positions) ->
    bool`` before it is accepted.  Raises PlanningError (E602) naming ``label``
    and what the last attempts violated.  ``extra_path_constraint`` is a
    (constraint, context) pair added at every collision point of an
    optimisation (upright held containers).  ``deadline`` (an ik.budget_clock value, None: none) bounds
    the planning thread's CPU time: no optimisation starts after it and RRT-Connect stops at it; past it, PlanningError E607
    naming what the attempts so far violated.
    """
    q0 = np.asarray(q0, float)
    q1 = np.asarray(q1, float)
    checker = checker if checker is not None else scene.collision_checker()
    infeasible: list[str] = []
    attempts = 0

    def accepted(positions: np.ndarray, what: str) -> bool:
        if not collision_free(checker, positions, options.check_step_rad):
            infeasible.append(f"dense re-check found a collision on {what}")
            return False
        if extra_check is not None and not extra_check(densify(positions, math.radians(1.0))):
            infeasible.append(f"dense re-check found a violated path constraint on {what}")
            return False
        return True

    where = f"{label}: " if label else ""

    def out_of_time() -> None:
        if past(deadline):
            raise PlanningError(f"{where}no collision-free path within the move's time budget after {attempts} "
                                f"attempts (violated: {', '.join(sorted(set(infeasible))[:8]) or 'unknown'})",
                                code=BUDGET_CODE)

    def optimise(guesses):
        nonlocal attempts, infeasible
        for method, guess in guesses:
            for n_collision in (options.collision_points, 2 * options.collision_points):
                out_of_time()
                attempts += 1
                trajopt, prog, result, named = _kto(scene, q0, q1, guess, kto_options, n_collision,
                                                    extra_path_constraint, deadline)
                if result is None and not past(deadline):  # the distance query failed at an iterate
                    infeasible = ["the distance query failed at an iterate of trajectory optimisation"]
                    break
                if result is None:
                    infeasible.append("trajectory optimisation stopped at the deadline")
                    out_of_time()
                if not result.is_success():
                    infeasible = _violations(trajopt, result, named, prog)
                    break
                path = trajopt.ReconstructTrajectory(result)
                if accepted(_sample_path(path, math.radians(1.0)), f"an optimised path ({n_collision} points)"):
                    return PathResult(path, method, attempts)
        return None

    # optimisation first for a constrained transit: it follows a thin valid set that uniform sampling rarely hits
    optimise_first = options.optimise_first or (extra_valid is not None and extra_path_constraint is not None)
    if optimise_first or options.optimise_rrt_guess:
        kto_options = _kto_options(scene, q0, q1, options)
    if optimise_first:
        n_cp = options.num_control_points
        guesses = [("kto", _straight_guess(q0, q1, n_cp))]
        for _ in range(options.perturbed_restarts):
            guess = _straight_guess(q0, q1, n_cp)
            guess[:, 1:-1] += rng.uniform(-options.perturbation_rad, options.perturbation_rad, (len(q0), n_cp - 2))
            guesses.append(("kto-perturbed", np.clip(guess, np.asarray(scene.q_lower)[:, None],
                                                     np.asarray(scene.q_upper)[:, None])))
        found = optimise(guesses)
        if found is not None:
            return found

    def rrt(validity, step_rad=max(options.rrt_step_rad, options.check_step_rad)):
        # edges checked at the exploration step; every use of the polyline checks it at check_step_rad
        return rrt_connect_path(checker, q0, q1, scene.q_lower, scene.q_upper, seed=int(rng.integers(1, 2**31 - 1)),
                                max_iterations=options.rrt_max_iterations, max_step_rad=step_rad,
                                extra_valid=validity, deadline=deadline)

    try:
        waypoints = rrt(extra_valid)
    except PlanningError as error:
        if error.code == BUDGET_CODE:
            infeasible.append(f"RRT-Connect: {error.message}")
            out_of_time()
        # a thin valid set (an upright held container) can defeat uniform sampling: optimisation with the same
        # constraints, from the straight guess, then from a path that ignores the extra test
        infeasible.append(f"RRT-Connect: {error.message}")
        if not (optimise_first or options.optimise_rrt_guess):
            kto_options = _kto_options(scene, q0, q1, options)
            found = optimise([("kto", _straight_guess(q0, q1, options.num_control_points))])
            if found is not None:
                return found
        if extra_valid is not None:
            try:
                guess = rrt(None)
            except PlanningError:
                out_of_time()
                guess = None
            if guess is not None:
                found = optimise([("kto-rrt", _fit_guess(densify(guess, 0.05), 3 * options.num_control_points))])
                if found is not None:
                    return found
        raise PlanningError(f"{where}no collision-free path after {attempts} trajectory optimisations and "
                            f"RRT-Connect (violated: {', '.join(sorted(set(infeasible))[:8]) or 'unknown'})",
                            code="E602") from None
    attempts += 1
    if options.optimise_rrt_guess:
        smooth = smooth_through(waypoints, options.smoothing_spacing_rad, options.spline_order)
        if accepted(_sample_path(smooth, math.radians(1.0)), "the smoothed RRT-Connect path"):
            return PathResult(smooth, "rrt-smooth", attempts, waypoints=np.asarray(waypoints))
        found = optimise([("kto-rrt", _fit_guess(densify(waypoints, 0.05), 3 * options.num_control_points))])
        if found is not None:
            return found
        if accepted(waypoints, "the RRT-Connect polyline"):
            return PathResult(None, "rrt-path", attempts, waypoints=np.asarray(waypoints))
        raise PlanningError(f"{where}no collision-free path after {attempts} attempts with trajectory optimisation "
                            f"and RRT-Connect (violated: {', '.join(sorted(set(infeasible))[:8]) or 'unknown'})",
                            code="E602")
    # the simplified polyline itself, joined by straight moves at rest (each one what Toppra gives on a straight
    # path): on the pancake's sampled transits it ran faster than the smoothed path retimed by Toppra, and costs no
    # retiming and no second dense check
    if accepted(waypoints, "the RRT-Connect polyline"):
        return PathResult(None, "rrt-path", attempts, waypoints=np.asarray(waypoints))
    if options.rrt_step_rad > options.check_step_rad:  # explored at a coarser step: again at the check's own step
        try:
            waypoints = rrt(extra_valid, options.check_step_rad)
        except PlanningError as error:
            infeasible.append(f"RRT-Connect: {error.message}")
            out_of_time()
        else:
            attempts += 1
            if accepted(waypoints, "the RRT-Connect polyline explored at the check step"):
                return PathResult(None, "rrt-path", attempts, waypoints=np.asarray(waypoints))
    raise PlanningError(f"{where}no collision-free path after {attempts} attempts with RRT-Connect "
                        f"(violated: {', '.join(sorted(set(infeasible))[:8]) or 'unknown'})", code="E602")


def check_polyline(checker, waypoints: np.ndarray, options: TrajectoryOptions, extra_check=None) -> str | None:
    """What is wrong with an RRT-Connect polyline joined by straight moves (None: free at the dense check step and
    ``extra_check(positions)`` true at every degree)."""
    if not collision_free(checker, waypoints, options.check_step_rad):
        return "the RRT-Connect polyline collides at the dense check step"
    if extra_check is not None and not extra_check(densify(waypoints, math.radians(1.0))):
        return "the RRT-Connect polyline violates a path constraint"
    return None


#: A path's clearance bound sits this far below what its closest end has (m): an end found by IK may sit right
#: at the bound.
END_CLEARANCE_SLACK_M = 0.001


def clearance_bound(options: TrajectoryOptions, weakest_end_m: float) -> float:
    """The clearance bound (m) a path keeps: ``options.clearance.min_distance_m``, lowered to
    :data:`END_CLEARANCE_SLACK_M` below ``weakest_end_m`` (what its closest end or kept configuration has),
    never below ``options.min_distance_floor_m``."""
    return min(options.clearance.min_distance_m,
               max(options.min_distance_floor_m, weakest_end_m - END_CLEARANCE_SLACK_M))


def clearance_influence_m(clearance: Clearance) -> float:
    """How far apart (m) a pair may be and still be measured by a path's clearance check: farther pairs are clear."""
    return max(clearance.influence_distance_m, clearance.min_distance_m + 0.002)


def _kto_options(scene, q0, q1, options: TrajectoryOptions) -> TrajectoryOptions:
    """The clearance bound cannot exceed what the ends have (:func:`clearance_bound`)."""
    end_clearance = min(scene.min_distance(q0, 0.1), scene.min_distance(q1, 0.1))
    bound = clearance_bound(options, end_clearance)
    if bound == options.clearance.min_distance_m:
        return options
    return dataclasses.replace(options, clearance=dataclasses.replace(options.clearance, min_distance_m=bound))


def smooth_through(waypoints: np.ndarray, spacing_rad: float, order: int = 4) -> BsplineTrajectory:
    """A clamped B-spline over s in [0, 1] whose control points lie along the polyline ``waypoints`` (K x 6) at
    most ``spacing_rad`` apart: it starts and ends on the polyline's ends and cuts each corner by about the
    spacing (the local convex-hull property keeps it near the checked polyline)."""
    waypoints = np.asarray(waypoints, float)
    length = float(np.sum(np.linalg.norm(np.diff(waypoints, axis=0), axis=1)))
    count = max(order + 2, int(math.ceil(length / spacing_rad)) + 1)
    control = _fit_guess(waypoints, count)
    basis = BsplineBasis(order, count, KnotVectorType.kClampedUniform, 0.0, 1.0)
    return BsplineTrajectory(basis, [control[:, k:k + 1] for k in range(count)])


def _sample_path(path, max_step_rad: float) -> np.ndarray:
    t0, t1 = path.start_time(), path.end_time()
    coarse = np.array([path.value(t).ravel() for t in np.linspace(t0, t1, 50)])
    spread = np.max(np.abs(np.diff(coarse, axis=0))) if len(coarse) > 1 else 0.0
    n = max(2, int(math.ceil(49 * spread / max_step_rad)) + 1)
    return np.array([path.value(t).ravel() for t in np.linspace(t0, t1, n)])


def densify(positions: np.ndarray, max_step_rad: float) -> np.ndarray:
    """Linear interpolation so that no two consecutive rows differ by more than ``max_step_rad`` in any joint."""
    positions = np.asarray(positions, float)
    if len(positions) < 2:
        return positions.copy()
    delta = np.diff(positions, axis=0)
    steps = np.maximum(1, np.ceil(np.max(np.abs(delta), axis=1) / max_step_rad)).astype(int)
    row = np.repeat(np.arange(len(delta)), steps)  # the segment of each new row
    k = np.arange(len(row)) - np.repeat(np.cumsum(steps) - steps, steps) + 1  # 1..steps within its segment
    rows = positions[:-1][row] + delta[row] * (k / steps[row])[:, None]
    return np.vstack([positions[:1], rows])


def first_collision(checker, positions: np.ndarray, max_step_rad: float = math.radians(1.0)) -> int | None:
    """Index (into the densified path) of the first configuration in collision, None when all are free."""
    dense = densify(positions, max_step_rad)
    free = checker.CheckConfigsCollisionFree(list(dense), parallelize=Parallelism(1))
    for k, ok in enumerate(free):
        if not ok:
            return k
    return None


#: :func:`collision_free` checks every 16th configuration first, then every 4th of the rest, then the others: a
#: colliding path (a blocked straight line, usually blocked over many configurations) is refused by the sparsest
#: pass alone.
COARSE_PASS_STRIDES = (16, 4)


def collision_free(checker, positions: np.ndarray, max_step_rad: float = math.radians(1.0), *,
                   swept: bool = True) -> bool:
    """Whether every configuration of ``positions`` densified to ``max_step_rad`` is free: the same configurations as
    :func:`first_collision`.  With ``swept`` (and a scene it covers), :class:`~kitchen_planner.planning.sweep.SweptChecker`
    measures some of them and proves the others free by a swept bound (the same answer; far less work away from
    obstacles); else in batched calls from sparse to dense (:data:`COARSE_PASS_STRIDES`, then the others), so that a
    path that collides is refused at a fraction of the cost."""
    dense = densify(positions, max_step_rad)
    checked = swept_checker(checker) if swept else None
    if checked is not None:
        return checked.all_free(dense)
    unchecked = np.ones(len(dense), bool)
    for stride in (*COARSE_PASS_STRIDES, 1):
        part = np.zeros(len(dense), bool)
        part[::stride] = True
        part[-1] = True
        part &= unchecked
        unchecked &= ~part
        if part.any() and not all(checker.CheckConfigsCollisionFree(list(dense[part]), parallelize=Parallelism(1))):
            return False
    return True


def rrt_connect_path(checker, q0, q1, lower, upper, *, seed: int = 1, max_iterations: int = 20000,
                     simplify: bool = True, shortcut_rounds: int = 8, max_step_rad: float = math.radians(1.0),
                     extra_valid=None, deadline: float | None = None) -> np.ndarray:
    """An RRT-Connect path (K x 6, rad) from OMPL, with ``checker`` as validity check; simplified.

    OMPL checks each edge at ``max_step_rad`` (converted to its resolution, a
    fraction of the space's extent), the same density the verification uses.
    ``extra_valid(q) -> bool`` adds a test of each configuration (an upright
    held container).  The budget is ``max_iterations`` of RRT-Connect's loop,
    and OMPL's generator is seeded with ``seed`` for every call: the same
    problem gives the same path in any process and under any load.  The
    simplification is at most ``shortcut_rounds`` rounds of OMPL's shortcutting
    (``reduceVertices`` + ``collapseCloseVertices``), until nothing changes.  ``deadline`` (an
    ik.budget_clock value: CPU time, not stretched by the machine's load) also ends the search: PlanningError E607
    when it does (it bounds a search that would otherwise run for minutes).
    """
    try:
        from ompl import base as ob, geometric as og, util as ou  # imported when a retry needs it
    except ImportError:
        raise PlanningError("the sampling-based retry needs OMPL, which is not installed: "
                            "run `pip install ompl` (it is a dependency of kitchen_planner)", code="E603") from None

    ou.setLogLevel(ou.LOG_NONE)
    ou.RNG.setSeed(int(seed))  # before the planner, sampler and simplifier draw their own generators
    space = ob.RealVectorStateSpace(0)
    for lo, hi in zip(lower, upper):
        space.addDimension(float(lo), float(hi))
    setup = og.SimpleSetup(space)
    dims = len(q0)

    def valid(state) -> bool:
        q = np.array([state[i] for i in range(dims)])
        return bool(checker.CheckConfigCollisionFree(q)) and (extra_valid is None or bool(extra_valid(q)))

    setup.setStateValidityChecker(valid)
    start, goal = space.allocState(), space.allocState()
    for i in range(dims):
        start[i] = float(q0[i])
        goal[i] = float(q1[i])
    setup.setStartAndGoalStates(start, goal)
    extent = float(np.linalg.norm(np.asarray(upper, float) - np.asarray(lower, float)))
    setup.getSpaceInformation().setStateValidityCheckingResolution(max_step_rad / extent)
    setup.setPlanner(og.RRTConnect(setup.getSpaceInformation()))
    iterations = [0]

    timed_out = [False]

    def budget_spent() -> bool:  # OMPL asks once per iteration of RRT-Connect's loop
        iterations[0] += 1
        if deadline is not None and iterations[0] % 64 == 0 and budget_clock() > deadline:
            timed_out[0] = True
        return iterations[0] > max_iterations or timed_out[0]

    solved = setup.solve(ob.PlannerTerminationCondition(budget_spent))
    if not solved or not setup.haveExactSolutionPath():
        if timed_out[0]:
            raise PlanningError(f"RRT-Connect found no path in the move's time budget ({iterations[0]} iterations)",
                                code=BUDGET_CODE)
        raise PlanningError(f"RRT-Connect found no path in {max_iterations} iterations", code="E603")
    path = og.PathGeometric(setup.getSolutionPath())
    if simplify:  # shortcutting in rounds, a count (a time budget would make the result depend on machine load)
        simplifier = og.PathSimplifier(setup.getSpaceInformation())
        for _ in range(shortcut_rounds):
            changed = simplifier.reduceVertices(path)
            changed = simplifier.collapseCloseVertices(path) or changed
            if not changed:
                break
    return np.array([[path.getState(k)[i] for i in range(dims)] for k in range(path.getStateCount())])


def retime_toppra(scene, path, options: TrajectoryOptions = TrajectoryOptions(), *, label: str = "",
                  min_grid_points: int = 100) -> tuple[np.ndarray, np.ndarray]:
    """Time-optimal retiming of ``path`` within scaled joint limits: (times from 0 (s), positions N x 6 (rad)).

    Toppra meets the limits at its grid points (at least ``min_grid_points``); a sharply curved path needs more
    of them for the samples between to stay within the limits too."""
    grid_options = CalcGridPointsOptions()
    grid_options.max_err = 1e-3
    grid_options.max_iter = 100
    grid_options.max_seg_length = min(0.02, 1.0 / max(1, min_grid_points))
    grid_options.min_points = int(min_grid_points)
    gridpoints = Toppra.CalcGridPoints(path, grid_options)
    toppra = Toppra(path, scene.plant, gridpoints)
    v = np.asarray(scene.v_max) * options.velocity_scale
    a = np.asarray(scene.a_max) * options.acceleration_scale
    toppra.AddJointVelocityLimit(-v, v)
    toppra.AddJointAccelerationLimit(-a, a)
    logger = logging.getLogger("drake")
    level = logger.level
    logger.setLevel(logging.CRITICAL)  # a failure is reported below as E604, not as Drake's log line
    try:
        s_trajectory = toppra.SolvePathParameterization()
    finally:
        logger.setLevel(level)
    if s_trajectory is None:
        raise PlanningError(f"{label}: Toppra found no time parameterisation within the joint limits", code="E604")
    timed = PathParameterizedTrajectory(path, s_trajectory)
    duration = timed.end_time() - timed.start_time()
    coarse = np.array([timed.value(t).ravel() for t in np.linspace(timed.start_time(), timed.end_time(), 60)])
    spread = np.max(np.abs(np.diff(coarse, axis=0))) if len(coarse) > 1 else 0.0
    n = max(2, int(math.ceil(59 * spread / options.sample_step_rad)) + 1,
            int(math.ceil(duration / options.sample_period_s)) + 1)
    times = np.linspace(timed.start_time(), timed.end_time(), n)
    positions = np.array([timed.value(t).ravel() for t in times])
    positions[0] = path.value(path.start_time()).ravel()
    positions[-1] = path.value(path.end_time()).ravel()
    return times - times[0], positions


def straight_segment(q0, q1, v_max, a_max, options: TrajectoryOptions = TrajectoryOptions()
                     ) -> tuple[np.ndarray, np.ndarray]:
    """Straight joint motion q0 -> q1 at rest at both ends, time-optimal within scaled limits (times from 0)."""
    q0 = np.asarray(q0, float)
    q1 = np.asarray(q1, float)
    delta = q1 - q0
    distance = np.abs(delta)
    if np.max(distance) < 1e-9:
        return np.array([0.0]), q0[None, :]
    v = np.asarray(v_max, float) * options.velocity_scale
    a = np.asarray(a_max, float) * options.acceleration_scale
    moving = distance > 1e-12
    s_velocity = float(np.min(v[moving] / distance[moving]))  # path parameter s in [0, 1]
    s_acceleration = float(np.min(a[moving] / distance[moving]))
    t_ramp = s_velocity / s_acceleration
    if s_acceleration * t_ramp ** 2 >= 1.0:  # triangular profile
        t_ramp = math.sqrt(1.0 / s_acceleration)
        t_cruise = 0.0
        s_velocity = s_acceleration * t_ramp
    else:
        t_cruise = (1.0 - s_acceleration * t_ramp ** 2) / s_velocity
    duration = 2.0 * t_ramp + t_cruise
    n = max(2, int(math.ceil(np.max(distance) / options.sample_step_rad)) + 1,
            int(math.ceil(duration / options.sample_period_s)) + 1)
    times = np.linspace(0.0, duration, n)
    s = np.empty_like(times)
    for k, t in enumerate(times):
        if t < t_ramp:
            s[k] = 0.5 * s_acceleration * t * t
        elif t < t_ramp + t_cruise:
            s[k] = 0.5 * s_acceleration * t_ramp ** 2 + s_velocity * (t - t_ramp)
        else:
            remaining = duration - t
            s[k] = 1.0 - 0.5 * s_acceleration * remaining * remaining
    s = np.clip(s, 0.0, 1.0)
    s[-1] = 1.0
    return times, q0[None, :] + s[:, None] * delta[None, :]
