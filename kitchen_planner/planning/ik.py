"""Inverse kinematics for key poses: position + orientation constraints, then collision.

Following spec/drake-notes.md, each key pose is solved first without the
collision constraint (from the previous configuration and a few seeded
alternatives), then, unless that solution already keeps the clearance, with
``AddMinimumDistanceLowerBoundConstraint`` seeded from it.  Every constraint carries a description so that a failure
names what could not be met.
"""

from __future__ import annotations

import dataclasses
import time
from dataclasses import dataclass

import numpy as np
from pydrake.math import RigidTransform, RotationMatrix
from pydrake.multibody.inverse_kinematics import InverseKinematics
from pydrake.solvers import SnoptSolver, Solve, SolverOptions

from kitchen_planner.errors import PlanningError
from kitchen_planner.planning.clearance import DEFAULT_CLEARANCE, Clearance, distance_constraint


@dataclass(frozen=True, eq=False)
class AngleConstraint:
    """The angle between a world vector and a TCP-fixed vector stays in [lower, upper] (rad)."""

    na_W: np.ndarray
    nb_T: np.ndarray
    lower_rad: float
    upper_rad: float
    description: str


@dataclass(frozen=True, eq=False)
class IkTarget:
    """A key pose in world terms: point Q fixed in the TCP frame goes to ``p_WQ`` (m).

    ``R_WT`` fixes the TCP orientation within ``theta_bound_rad`` (None: free);
    ``angles`` add vector-angle constraints (upright containers, tool axes).
    """

    label: str
    p_WQ: np.ndarray
    p_TQ: np.ndarray
    tolerance_m: float = 0.004
    R_WT: RotationMatrix | None = None
    theta_bound_rad: float = 0.02
    angles: tuple[AngleConstraint, ...] = ()


@dataclass(frozen=True)
class IkOptions:
    """Inverse kinematics settings (m, rad)."""

    clearance: Clearance = DEFAULT_CLEARANCE
    extra_seeds: int = 6
    seed_spread_rad: float = 0.6
    wide_seeds: int = 8  # seeds drawn over the whole joint range, tried last
    retry_wide_seeds: int = 24  # when every seed fails: this many more over the whole range (a second round)
    #: SNOPT's cap for one collision-constrained solve (an iteration count: deterministic under any load).  A solve
    #: that cannot meet the clearance from its seed otherwise runs to SNOPT's default limit: 29 s for one turner
    #: pose in a frying pan, and a key pose tries up to 40 seeds.
    collision_major_iterations: int = 100


#: Code of a move (a key pose's IK, a path) that found nothing within its budget.
BUDGET_CODE = "E607"


def budget_clock() -> float:
    """The clock (s) every planning budget and deadline runs on: the CPU time of the planning thread.  Wall time
    stretches with the machine's load (eight sessions on two cores made a 90 s move budget about 20 s of work, and
    whether a hard carry was planned depended on what else ran: E607 moving with load); this thread's CPU time
    counts the planner's own work only (the collision checks and solves run in it: Parallelism(1))."""
    return time.thread_time()


class _OutOfTime(Exception):
    """Raised inside a solve (its visualization callback) once the move's deadline has passed."""


def stop_at(prog, deadline: float | None) -> None:
    """Make SNOPT stop ``prog``'s solve once :func:`budget_clock` passes ``deadline`` (None: never): a callback
    evaluated with its costs raises, Drake stops SNOPT and ``Solve`` raises RuntimeError (:func:`past`)."""
    if deadline is None:
        return

    def callback(_values) -> None:
        if budget_clock() > deadline:
            raise _OutOfTime("the move's time budget is spent")

    prog.AddVisualizationCallback(callback, prog.decision_variables()[:1])


def past(deadline: float | None) -> bool:
    """Whether ``deadline`` (a :func:`budget_clock` value, None: none) has passed."""
    return deadline is not None and budget_clock() > deadline


#: What Drake's geometry query says when FCL's narrow phase fails on one configuration (GJK/EPA on a nearly
#: touching capsule pair: "The origin is outside of the polytope"); SNOPT's solve then raises RuntimeError.
_GEOMETRY_QUERY_FAILURE = "Error with configuration"


def geometry_query_failed(error: RuntimeError) -> bool:
    """Whether a solve stopped because the distance query failed at one of its iterates: that start fails (the
    caller tries the next one), it is no error of the recipe or the kitchen."""
    return _GEOMETRY_QUERY_FAILURE in str(error)


def _add_constraints(ik: InverseKinematics, scene, target: IkTarget) -> None:
    plant = scene.plant
    world = plant.world_frame()
    tcp = scene.tcp
    tol = np.full(3, target.tolerance_m)
    binding = ik.AddPositionConstraint(frameB=tcp, p_BQ=np.asarray(target.p_TQ, float), frameA=world,
                                       p_AQ_lower=np.asarray(target.p_WQ) - tol,
                                       p_AQ_upper=np.asarray(target.p_WQ) + tol)
    binding.evaluator().set_description(f"position of {target.label}")
    if target.R_WT is not None:
        binding = ik.AddOrientationConstraint(world, target.R_WT, tcp, RotationMatrix(), target.theta_bound_rad)
        binding.evaluator().set_description(f"orientation of {target.label}")
    for angle in target.angles:
        binding = ik.AddAngleBetweenVectorsConstraint(world, np.asarray(angle.na_W, float), tcp,
                                                      np.asarray(angle.nb_T, float), angle.lower_rad,
                                                      angle.upper_rad)
        binding.evaluator().set_description(f"{angle.description} ({target.label})")


def _solve_once(scene, target: IkTarget, seed: np.ndarray, q_nominal: np.ndarray,
                collision: bool, options: IkOptions, deadline: float | None = None):
    plant_context = scene.plant.GetMyMutableContextFromRoot(scene.solve_context())
    ik = InverseKinematics(scene.plant, plant_context)
    _add_constraints(ik, scene, target)
    if collision:
        binding = ik.get_mutable_prog().AddConstraint(distance_constraint(scene, options.clearance), ik.q())
        binding.evaluator().set_description(f"clearance: every pair at its bound ({target.label})")
    prog = ik.get_mutable_prog()
    q = ik.q()
    prog.AddBoundingBoxConstraint(scene.q_lower, scene.q_upper, q)  # the controller's ranges, within the model's
    prog.AddQuadraticErrorCost(np.eye(len(q_nominal)), q_nominal, q)
    prog.SetInitialGuess(q, seed)
    solver_options = SolverOptions()
    if collision:
        solver_options.SetOption(SnoptSolver.id(), "Major iterations limit", int(options.collision_major_iterations))
    stop_at(prog, deadline)
    try:
        result = Solve(prog, None, solver_options)
    except RuntimeError as error:
        if past(deadline) or geometry_query_failed(error):
            return None, prog, None  # stopped at the deadline (the caller reports the budget), or this start failed
        raise
    if not result.is_success():
        return result, prog, None
    # the solver meets bounds to its tolerance (~1e-6 rad): a solution at a joint limit is put back on it, so that
    # the exported path never leaves the controller's range (J6 = 360.001 deg)
    return result, prog, np.clip(result.GetSolution(q), scene.q_lower, scene.q_upper)


#: Two solutions without collision this close in every joint (rad) start the collision solve at the same point.
SAME_SOLUTION_RAD = 1e-3


def _structured_seeds(scene, target: IkTarget, q_previous: np.ndarray) -> list[np.ndarray]:
    """Seeds that avoid the wrist singularity (joint5 near 0, where joint4 drifts to its limit):
    the previous configuration with joint4 folded into joint6, and arm poses facing the target."""
    seeds = []
    folded = q_previous.copy()
    folded[5] = folded[5] + folded[3]
    folded[3] = 0.0
    seeds.append(np.clip(folded, scene.q_lower, scene.q_upper))
    yaw = float(np.arctan2(target.p_WQ[1], target.p_WQ[0]))
    for wrist in (-1.2, 1.2):
        seed = np.array([yaw, -0.3, -1.2, 0.0, wrist, 0.0])
        seeds.append(np.clip(seed, scene.q_lower, scene.q_upper))
    return seeds


def solve_ik(scene, target: IkTarget, q_previous: np.ndarray, rng: np.random.Generator,
             options: IkOptions = IkOptions(), *, collision: bool = True, context: str = "",
             hints: tuple[np.ndarray, ...] = (), prefer_hints: bool = False, retry: bool = False,
             deadline: float | None = None) -> np.ndarray:
    """A configuration (rad) reaching ``target`` close to ``q_previous``; PlanningError naming the violated constraints.

    Seeds: the previous configuration, the ``hints`` (e.g. the configuration
    that grasped the object being put back), then ``options.extra_seeds``
    perturbations of the previous one drawn from ``rng`` and the scene's home
    configuration.  ``prefer_hints`` tries the hints first and stays close
    to them (putting an object back where it was grasped: the arm returns to
    the wrist branch it grasped with, the transit before takes any rotation).
    When every seed fails, a second round tries ``options.retry_wide_seeds``
    more over the whole joint range, each solved without collision staying near its own seed (another
    branch of the arm), then, unless already clear, with collision from there.  Solutions stay within ``scene.q_lower``
    .. ``scene.q_upper`` (the controller's ranges).  Seeds whose solution without collision is one already tried
    (within :data:`SAME_SOLUTION_RAD`) are not solved with collision again.  ``deadline`` (a
    budget_clock() value) bounds the planning thread's CPU time: past it, PlanningError E607 (:func:`check_deadline`).
    """
    q_previous = np.asarray(q_previous, float)
    hint_seeds = [np.asarray(h, float) for h in hints]
    seeds = (hint_seeds + [q_previous] if prefer_hints else [q_previous] + hint_seeds) \
        + _structured_seeds(scene, target, q_previous)
    q_nominal = hint_seeds[0] if (prefer_hints and hint_seeds) else q_previous
    for _ in range(options.extra_seeds):
        seeds.append(np.clip(q_previous + rng.uniform(-options.seed_spread_rad, options.seed_spread_rad,
                                                       q_previous.shape), scene.q_lower, scene.q_upper))
    seeds.append(np.asarray(scene.q_home, float))
    for _ in range(options.wide_seeds):
        seeds.append(rng.uniform(scene.q_lower, scene.q_upper))
    last_failure = None
    relaxed = dataclasses.replace(target, tolerance_m=5.0 * target.tolerance_m,
                                  theta_bound_rad=max(0.15, 5.0 * target.theta_bound_rad))
    tried: list[np.ndarray] = []  # solutions without collision already solved with collision
    out_of_time = False
    for seed in seeds:
        if past(deadline):
            out_of_time = True
            break
        # the second round explores other branches of the arm: each wide seed's solve without collision stays near
        # the seed itself (a collision solve from there still comes as close to q_previous as it can).  Pulled
        # towards q_previous, they all converged on the one configuration nearest it (in a deep pot the ladle's dip
        # from the pose above it: 50 solutions without collision, 4 distinct, all in collision, E601), and a
        # configuration already tried is not solved with collision again
        nominal = seed if retry else q_nominal
        result, prog, q_free = _solve_once(scene, target, seed, nominal, False, options)
        if q_free is None:  # continuation: a looser problem first, then the exact one from its solution
            last_failure = (result, prog)
            _, _, q_loose = _solve_once(scene, relaxed, seed, nominal, False, options)
            if q_loose is None:
                continue
            result, prog, q_free = _solve_once(scene, target, q_loose, nominal, False, options)
            if q_free is None:
                continue
        if not collision:
            return q_free
        if scene.min_distance(q_free, options.clearance.influence_distance_m) >= options.clearance.min_distance_m:
            return q_free  # already clear (the checker's padded distances): the collision solve would keep it
        if any(np.max(np.abs(q_free - other)) < SAME_SOLUTION_RAD for other in tried):
            continue  # the same start as a collision solve that failed: it would fail again
        tried.append(q_free)
        result, prog, q = _solve_once(scene, target, q_free, q_nominal, True, options, deadline)
        if q is not None:
            return q
        if result is not None:
            last_failure = (result, prog)
        elif past(deadline):
            out_of_time = True
            break
    if not retry and not out_of_time:
        retry_options = dataclasses.replace(options, extra_seeds=0, wide_seeds=options.retry_wide_seeds)
        try:  # wide seeds only: an unusual branch of the arm (the next path joins it however far it is)
            return solve_ik(scene, target, q_previous, rng, retry_options, collision=collision, context=context,
                            hints=hints, prefer_hints=prefer_hints, retry=True, deadline=deadline)
        except PlanningError as error:
            if error.code == BUDGET_CODE:
                raise
    names = []
    if last_failure is not None:
        result, prog = last_failure
        try:
            names = list(result.GetInfeasibleConstraintNames(prog))
        except Exception:  # pragma: no cover - solver without that information
            names = []
    where = f"{context}: " if context else ""
    budget = " within the move's time budget" if out_of_time else ""
    raise PlanningError(f"{where}no joint configuration reaches {target.label}{budget} "
                        f"(violated: {', '.join(sorted(set(names))) or 'unknown'})",
                        code=BUDGET_CODE if out_of_time else "E601")


#: A Cartesian chain (:func:`cartesian_chain`) moves the TCP at most this far (m) and turns it at most this much
#: (rad) from one solved configuration to the next.
CHAIN_STEP_M = 0.01
CHAIN_STEP_RAD = 0.05
#: A chain step whose solution moves a joint further than this (rad) has left the arm's branch (a solve that
#: jumped across the wrist singularity): the chain fails there.
CHAIN_JUMP_RAD = 0.35
#: Each chain configuration reaches its TCP pose within these bounds (m, rad).
CHAIN_TOLERANCE_M = 0.0005
CHAIN_THETA_RAD = 0.002


def cartesian_chain(scene, q_start: np.ndarray, X_goal: RigidTransform, label: str = "",
                    deadline: float | None = None) -> np.ndarray | None:
    """Configurations (K x 6, rad) from ``q_start`` that move the TCP along the straight line to ``X_goal``, its
    orientation turned evenly on the way (slerp), each solved without collision from the one before and staying
    near it (the same branch of the arm); None when a step has no solution, jumps more than CHAIN_JUMP_RAD in a
    joint, or ``deadline`` passes.  Collision and a held object's tilt are left to the caller's check of the
    polyline.

    The straight joint line between two configurations of one TCP line is not that line: near the wrist
    singularity (joint5 near 0) joints 4 and 6 swing against each other, and a ladle lowered 0.11 m onto its pour
    over the frying pan, its cup level at both ends, tilted 23 deg on the way (webstyle/dev a12-souffle-pancake)."""
    q = np.asarray(q_start, float)
    X0 = scene.tcp_pose(q)
    p0, p1 = X0.translation(), X_goal.translation()
    quat0, quat1 = X0.rotation().ToQuaternion(), X_goal.rotation().ToQuaternion()
    turn = X0.rotation().inverse().multiply(X_goal.rotation()).ToAngleAxis().angle()
    steps = max(1, int(np.ceil(max(np.linalg.norm(p1 - p0) / CHAIN_STEP_M, turn / CHAIN_STEP_RAD))))
    chain = [q]
    for k in range(1, steps + 1):
        if past(deadline):
            return None
        s = k / steps
        R = RotationMatrix(quat0.slerp(s, quat1))
        target = IkTarget(f"{label} (straight line, {k}/{steps})", p0 + s * (p1 - p0), np.zeros(3),
                          CHAIN_TOLERANCE_M, R, CHAIN_THETA_RAD)
        _, _, q_next = _solve_once(scene, target, chain[-1], chain[-1], False, IkOptions())
        if q_next is None or np.max(np.abs(q_next - chain[-1])) > CHAIN_JUMP_RAD:
            return None
        chain.append(q_next)
    return np.array(chain)
