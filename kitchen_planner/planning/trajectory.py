"""Joint-space paths between key poses and their timing.

- :func:`optimise_path`: KinematicTrajectoryOptimization from q0 to q1 with
  ``MinimumDistanceLowerBoundConstraint`` at path points (collision through
  SceneGraph), retried from perturbed control points and from an OMPL
  RRT-Connect path when the straight-line guess fails;
- :func:`rrt_connect_path`: OMPL RRT-Connect with the scene's collision checker
  as validity checker, simplified (the retry guess and the benchmark baseline);
- :func:`retime_toppra`: time-optimal retiming within joint velocity and
  acceleration limits (Toppra), sampled densely;
- :func:`straight_segment`: a short straight joint-space motion with the
  time-optimal trapezoidal profile under the same limits (what Toppra gives on
  a straight path), for approaches, lifts and mixing circles;
- :func:`first_collision`: dense collision check (no two checked
  configurations more than ``max_step_rad`` apart).

All angles rad, times s, distances m.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np
from pydrake.multibody.inverse_kinematics import MinimumDistanceLowerBoundConstraint
from pydrake.multibody.optimization import CalcGridPointsOptions, Toppra
from pydrake.planning import KinematicTrajectoryOptimization
from pydrake.solvers import SnoptSolver, Solve, SolverOptions
from pydrake.trajectories import BsplineTrajectory, PathParameterizedTrajectory

from kitchen_planner.errors import PlanningError
from kitchen_planner.planning.clearance import DEFAULT_CLEARANCE, Clearance, distance_constraint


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
    perturbed_restarts: int = 1
    perturbation_rad: float = 0.3
    rrt_time_limit_s: float = 2.0
    solver_major_iterations: int = 100  # SNOPT's cap for one trajectory optimisation (an iteration cap, not a
    # time limit, so that results stay deterministic)
    velocity_scale: float = 0.95  # retime within this fraction of the joint velocity limits
    acceleration_scale: float = 0.95
    sample_step_rad: float = math.radians(0.5)  # stored samples: at most this joint motion apart
    sample_period_s: float = 0.05  # and at most this far apart in time


@dataclass(frozen=True, eq=False)
class PathResult:
    """A path found between two configurations: the trajectory (Drake) and how it was found."""

    path: object  # pydrake Trajectory with values (6,) over [start_time, end_time]; None for "rrt-path"
    method: str  # "kto", "kto-perturbed", "kto-rrt", "rrt-path"
    attempts: int
    waypoints: np.ndarray | None = None  # "rrt-path": the checked RRT-Connect polyline (K x 6), joined straight


def _straight_guess(q0, q1, n):
    return np.linspace(q0, q1, n).T


def _kto(scene, context_cache, q0, q1, guess_points: np.ndarray, options: TrajectoryOptions, n_collision: int,
         extra_path_constraint=None):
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
    plant_context = context_cache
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
    result = Solve(prog, None, solver_options)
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
                  *, checker=None, label: str = "", extra_path_constraint=None, extra_check=None) -> PathResult:
    """A collision-free path from q0 to q1 (rad) by KinematicTrajectoryOptimization, with the retry policy.

    Tries the straight-line guess, then ``options.perturbed_restarts`` guesses
    with perturbed inner control points, then an RRT-Connect path as the
    guess.  Each candidate is re-checked densely with ``checker`` (the scene's
    collision checker) and ``extra_check(positions) -> bool`` before it is
    accepted.  When even the RRT-Connect guess does not converge, the
    RRT-Connect polyline itself (every edge checked) is returned as
    ``method="rrt-path"``.  Raises PlanningError naming ``label`` and the infeasible
    constraints of the last attempt.  ``extra_path_constraint`` is a
    (constraint, context) pair added at every collision point (upright held
    containers).
    """
    q0 = np.asarray(q0, float)
    q1 = np.asarray(q1, float)
    checker = checker if checker is not None else scene.collision_checker()
    # the clearance bound cannot exceed what the ends have (an end found by IK may sit right at the bound)
    end_clearance = min(scene.min_distance(q0, 0.1), scene.min_distance(q1, 0.1))
    bound = min(options.clearance.min_distance_m, max(options.min_distance_floor_m, end_clearance - 0.001))
    if bound != options.clearance.min_distance_m:
        options = dataclasses.replace(options, clearance=dataclasses.replace(options.clearance, min_distance_m=bound))
    diagram_context = scene.diagram.CreateDefaultContext()
    plant_context = scene.plant.GetMyMutableContextFromRoot(diagram_context)
    n_cp = options.num_control_points
    guesses = [("kto", _straight_guess(q0, q1, n_cp))]
    for _ in range(options.perturbed_restarts):
        guess = _straight_guess(q0, q1, n_cp)
        guess[:, 1:-1] += rng.uniform(-options.perturbation_rad, options.perturbation_rad, (len(q0), n_cp - 2))
        guess = np.clip(guess, np.asarray(scene.q_lower)[:, None], np.asarray(scene.q_upper)[:, None])
        guesses.append(("kto-perturbed", guess))
    infeasible: list[str] = []
    attempts = 0
    rrt_tried = False
    rrt_waypoints = None
    index = 0
    while True:
        if index < len(guesses):
            method, guess = guesses[index]
            index += 1
        elif not rrt_tried:
            rrt_tried = True
            try:
                waypoints = rrt_connect_path(checker, q0, q1, scene.q_lower, scene.q_upper,
                                             seed=int(rng.integers(1, 2**31 - 1)),
                                             time_limit_s=options.rrt_time_limit_s)
            except PlanningError as error:
                infeasible.append(f"RRT-Connect: {error.message}")
                break
            rrt_waypoints = waypoints
            method, guess = "kto-rrt", _fit_guess(densify(waypoints, 0.05), 3 * n_cp)
        else:
            break
        for n_collision in (options.collision_points, 2 * options.collision_points):
            attempts += 1
            trajopt, prog, result, named = _kto(scene, plant_context, q0, q1, guess, options, n_collision,
                                                extra_path_constraint)
            if not result.is_success():
                infeasible = _violations(trajopt, result, named, prog)
                break
            path = trajopt.ReconstructTrajectory(result)
            positions = _sample_path(path, math.radians(1.0))
            if first_collision(checker, positions, options.check_step_rad) is not None:
                infeasible = [f"dense re-check found a collision with {n_collision} collision points"]
                continue
            if extra_check is not None and not extra_check(positions):
                infeasible = [f"dense re-check found a violated path constraint with {n_collision} points"]
                continue
            return PathResult(path, method, attempts)
    if rrt_waypoints is not None:
        if first_collision(checker, rrt_waypoints, options.check_step_rad) is not None:
            infeasible.append("the RRT-Connect path collides when checked at 1 deg")
        elif extra_check is not None and not extra_check(densify(rrt_waypoints, math.radians(1.0))):
            infeasible.append("the RRT-Connect path violates a path constraint")
        else:
            return PathResult(None, "rrt-path", attempts, waypoints=np.asarray(rrt_waypoints))
    where = f"{label}: " if label else ""
    raise PlanningError(f"{where}no collision-free path after {attempts} trajectory optimisations and RRT-Connect "
                        f"(violated: {', '.join(sorted(set(infeasible))[:8]) or 'unknown'})", code="E602")


def _sample_path(path, max_step_rad: float) -> np.ndarray:
    t0, t1 = path.start_time(), path.end_time()
    coarse = np.array([path.value(t).ravel() for t in np.linspace(t0, t1, 50)])
    spread = np.max(np.abs(np.diff(coarse, axis=0))) if len(coarse) > 1 else 0.0
    n = max(2, int(math.ceil(49 * spread / max_step_rad)) + 1)
    return np.array([path.value(t).ravel() for t in np.linspace(t0, t1, n)])


def densify(positions: np.ndarray, max_step_rad: float) -> np.ndarray:
    """Linear interpolation so that no two consecutive rows differ by more than ``max_step_rad`` in any joint."""
    positions = np.asarray(positions, float)
    rows = [positions[0]]
    for a, b in zip(positions[:-1], positions[1:]):
        steps = max(1, int(math.ceil(np.max(np.abs(b - a)) / max_step_rad)))
        for k in range(1, steps + 1):
            rows.append(a + (b - a) * (k / steps))
    return np.array(rows)


def first_collision(checker, positions: np.ndarray, max_step_rad: float = math.radians(1.0)) -> int | None:
    """Index (into the densified path) of the first configuration in collision, None when all are free."""
    dense = densify(positions, max_step_rad)
    for k, q in enumerate(dense):
        if not checker.CheckConfigCollisionFree(q):
            return k
    return None


def rrt_connect_path(checker, q0, q1, lower, upper, *, seed: int = 1, time_limit_s: float = 2.0,
                     simplify: bool = True, max_step_rad: float = math.radians(1.0)) -> np.ndarray:
    """An RRT-Connect path (K x 6, rad) from OMPL, with ``checker`` as validity check; simplified.

    OMPL checks each edge at ``max_step_rad`` (converted to its resolution, a
    fraction of the space's extent), the same density the verification uses.
    """
    try:
        from ompl import base as ob, geometric as og, util as ou  # imported when a retry needs it
    except ImportError:
        raise PlanningError("the sampling-based retry needs OMPL, which is not installed: "
                            "run `pip install ompl` (it is a dependency of kitchen_planner)", code="E603") from None

    ou.setLogLevel(ou.LOG_NONE)
    ou.RNG.setSeed(int(seed))
    space = ob.RealVectorStateSpace(0)
    for lo, hi in zip(lower, upper):
        space.addDimension(float(lo), float(hi))
    setup = og.SimpleSetup(space)
    dims = len(q0)

    def valid(state) -> bool:
        return bool(checker.CheckConfigCollisionFree(np.array([state[i] for i in range(dims)])))

    setup.setStateValidityChecker(valid)
    start, goal = space.allocState(), space.allocState()
    for i in range(dims):
        start[i] = float(q0[i])
        goal[i] = float(q1[i])
    setup.setStartAndGoalStates(start, goal)
    extent = float(np.linalg.norm(np.asarray(upper, float) - np.asarray(lower, float)))
    setup.getSpaceInformation().setStateValidityCheckingResolution(max_step_rad / extent)
    setup.setPlanner(og.RRTConnect(setup.getSpaceInformation()))
    solved = setup.solve(float(time_limit_s))
    if not solved or not setup.haveExactSolutionPath():
        raise PlanningError(f"RRT-Connect found no path in {time_limit_s:g} s", code="E603")
    if simplify:
        setup.simplifySolution()  # no time budget: the result must not depend on machine load
    path = setup.getSolutionPath()
    return np.array([[path.getState(k)[i] for i in range(dims)] for k in range(path.getStateCount())])


def retime_toppra(scene, path, options: TrajectoryOptions = TrajectoryOptions(), *, label: str = ""
                  ) -> tuple[np.ndarray, np.ndarray]:
    """Time-optimal retiming of ``path`` within scaled joint limits: (times from 0 (s), positions N x 6 (rad))."""
    grid_options = CalcGridPointsOptions()
    grid_options.max_err = 1e-3
    grid_options.max_iter = 100
    grid_options.max_seg_length = 0.02
    grid_options.min_points = 100
    gridpoints = Toppra.CalcGridPoints(path, grid_options)
    toppra = Toppra(path, scene.plant, gridpoints)
    v = np.asarray(scene.v_max) * options.velocity_scale
    a = np.asarray(scene.a_max) * options.acceleration_scale
    toppra.AddJointVelocityLimit(-v, v)
    toppra.AddJointAccelerationLimit(-a, a)
    s_trajectory = toppra.SolvePathParameterization()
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
