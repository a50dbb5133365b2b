"""The independent verifier: what the controller will execute, checked in the verifier's own model.

Inputs: an :class:`~kitchen_planner.verification.path.ExecutedPath` (the points the controller moves through,
joint-linear between them, exact stops or blends) and the layout; for timing, the timed samples the controller
or the stream follows.  Nothing of the planner is used: not its scenes, checker, interpolation or held-object
poses (:mod:`kitchen_planner.verification.model` builds the verifier's own plant).

Checks, each refused with an :class:`~kitchen_planner.errors.ExportError` naming step, primitive and time:

E731 clearance
    Every pair of a moving body (arm link, gripper, held object) and anything else stays at least
    ``margin_m`` apart (clearance.KITCHEN_MARGIN_M: 10 mm by default, configurable, stated in every report), over
    the *swept* motion: between checked configurations the verifier advances by at most the local slack divided by
    a bound on how far any moving point travels per radian (:meth:`KitchenModel.lever_radii`), so no point between
    two checks can close the gap (conservative advancement).  A path point need not be measured at all when the
    same bound, from the last measured configuration of its primitive, proves that every pair there stays at or above
    both its bound and the closest distance of its kind reported so far (``Walk._reach_of``): it can neither fail
    nor change the report, which thus states what measuring every point would (``bounded_configurations`` counts
    those points).  Pairs a primitive brings close on purpose keep their
    own bound instead, during that primitive only: the table ``task_contacts`` (clearance.TASK_CONTACTS, read as
    data and checked here with the verifier's own model and geometry), keyed by the primitive of the point's
    segment, the moving side (held object or gripper), the held object's role or model and the other object's
    role; the object the fingers close on or let go of is the one whose grasp frame the verifier finds within
    ``contact_zone_m`` of the TCP.  The report gives the true minimum over everything checked and the closest pair
    outside task contacts.  A measurement asks for every pair within ``measure_within_m``; close to something it
    asks within :data:`NEAR_WITHIN_M` first and keeps that answer only where it provably decides the measurement as
    the whole one would (``Walk._near_measurement``: the same slack, reach, minima and refusals).
E732 / E733 / E734 velocity, acceleration, jerk of timed samples (finite differences) within the joint limits
    (jerk: ``jerk_limit`` rad/s^3), up to ``limit_tolerance`` (relative, 1e-6: float rounding, not a margin).
    For a trajectory whose velocity stays within V and whose acceleration within A, the finite differences of any
    samples of it stay within V and A (a difference quotient of positions is a mean velocity; a difference of two
    such means over the distance of their midpoints is a mean acceleration), so an exactly limited trajectory passes
    at any sample spacing and nothing over the limit is "finite-difference noise".
E735 tilt
    Held containers (``container_roles``) stay within ``upright_limit_rad`` of upright from their grasp until
    their pour or add; held tools whose contents spill (``spill_tools``: ladle, spoon) keep their cup (tip frame
    z) within the same limit while they carry into a pour.  Checked continuously like clearance (a joint motion of
    dq turns any body by at most sum |dq|).
E736 grasp and finger widths
    The verifier's gripper has its fingers on prismatic joints (:mod:`kitchen_planner.verification.model`), set
    from the grip commands: fully open until the first command, then each command's opening (the job file's width;
    a plan's stored samples carry none: open fully, close until the fingers touch).  The gripper closes only where
    an object's grasp frame is within ``grasp_capture_m`` of the TCP, the fingers at their opening must not cut
    into it, and closing each finger until it touches the object (in the verifier's own geometry, at the object's
    actual pose) gives the object's width between the fingers: the commanded close width must match it within
    ``grip_width_tolerance_m`` (wider: the fingers would not hold it; narrower: they would press into it), the
    fingers may not stop wider than the object's width across its grasp frame from its model alone
    (:meth:`KitchenModel.grasp_width_m`: they would be closing on something else), and an object the closing
    fingers do not touch is refused.  The symmetric fingers centre the object between
    them: it is held where they push it (at most ``grip_centring_limit_m`` off the TCP, else refused).  An open
    command must clear the held object's sides.  While moving, the fingers are at their commanded opening in
    every clearance check.
E737 joint position limits at every point.
E730 food bodies (``ExecutedPath.foods``, from Plan.foods: :mod:`kitchen_planner.verification.food`)
    Each food body is a free body of the verifier's model from its own model file, present from its track's first
    time on.  Resting, it lies still where its interval's first sample puts it (a resting body that moves more than
    ``food_track_tolerance_m`` is refused) and is an obstacle of role ``food``: the arm, the gripper and the held
    object keep the margin from it, except the pairs of the verifier's own table ``food_contacts`` (the held
    turner sliding in under the body it takes on at the end of that primitive: not measured, as the planner leaves
    it out).  Carried (its surface ``""``), it rides rigidly on the held object at the pose it had relative to it
    at the pick-up, in the verifier's own held-object pose, and is checked as part of it (its task contacts, the
    margin; against the hand at the self margin).  A body whose carried interval starts at the very instant the
    gripper closes (a container lifted with the food resting in it: the planner's pick-up and the grip share one
    time) is taken on by that close, which must grasp the object it rested on; a carried interval starting with
    nothing held and no close at that instant is refused.  Every carried sample of the track must lie within
    ``food_track_tolerance_m`` of that pose (else it "jumps away" from the tool).  Each time it comes to rest (poured
    or let go) it must lie on its surface: at most ``food_rest_float_m`` above it and no more than
    ``food_rest_sink_m`` into it, measured between its shapes and the surface's, and lie on one of its faces (its z
    axis within ``food_rest_tilt_rad`` of vertical).
A blend point (``@P``) is accepted only where the corner the controller may cut (the parallelogram spanned by
the deceleration of the move into it and the acceleration of the move out of it) fits in the local slack and
tilt budget; events (grip, wait, change) and the ends are exact stops.

Lengths m, angles rad, times s.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from pydrake.math import RigidTransform

from kitchen_planner.errors import ExportError
from kitchen_planner.planning.clearance import (KITCHEN_MARGIN_M, KITCHEN_MARGIN_TARGET_M, SELF_MARGIN_M, TASK_CONTACTS,
                                                ANY, TaskContact, task_contact_bound)
from kitchen_planner.verification.food import FoodBodyTrack, food_intervals, pose_deviation_m
from kitchen_planner.verification.model import FOOD_ROLE, Contact, KitchenModel
from kitchen_planner.verification.path import ExecutedPath, SegmentLabel, note_segment

#: The ``others`` token of :data:`FOOD_CONTACTS`: the food body the held tool takes on at the end of the primitive.
TAKEN_ON = "taken on"
#: The verifier's own table of food task contacts (its copy of the intent of the planner's ``under_food`` filter,
#: docs/clearance.md): primitive kind, held tool, the food body, bound (-inf: the pair is not measured).
FOOD_CONTACTS: tuple[TaskContact, ...] = (
    TaskContact("flip", "held", ("turner",), (TAKEN_ON,), -math.inf,
                "the turner's blade sliding in under the pancake it then turns over (the rigid model disc lies on "
                "the hot plate; the real one rides up onto the blade)"),
    TaskContact("scoop", "held", ("turner",), (TAKEN_ON,), -math.inf,
                "the turner's blade sliding in under the pancake it then carries to the plate"),
)


#: How many measured configurations a walk remembers (to not measure one twice); cleared when full; 0: none.
#: (The exporter's point selection and the check of what it wrote share one table: about 7,600 for the pancake.)
MEASURED_KEPT = 32768
#: A measurement close to something asks SceneGraph for the pairs within this distance first (m; 0: never), and
#: for every pair within ``measure_within_m`` only when those do not decide it exactly (Walk._near_measurement):
#: the query's cost grows with the distance it searches (about 0.07 ms at 20 mm, 0.18 at 60, same state).
NEAR_WITHIN_M = 0.03
#: ... when the walk's last measured slack was at most this (m).
NEAR_ATTEMPT_SLACK_M = 0.02
#: Whether path points the swept bound of a measured configuration covers are left unmeasured (Walk._reach_of);
#: False measures every one (the same verdicts and reported minima, more signed-distance queries).
BOUND_SKIPS = True


@dataclass(frozen=True)
class VerifierSettings:
    """What the verifier demands (m, rad, s); every report states them."""

    margin_m: float = KITCHEN_MARGIN_M
    self_margin_m: float = SELF_MARGIN_M  # between the robot's own bodies (and the held object against the arm)
    contact_margin_m: float = 0.0  # the least any task contact keeps, whatever the table says
    contact_zone_m: float = 0.08  # the gripper's task contacts: with the object whose grasp frame is this near the TCP
    task_contacts: tuple[TaskContact, ...] = TASK_CONTACTS  # pairs close on purpose, per primitive (clearance.py)
    measure_within_m: float = 0.06  # pairs farther apart are not measured (slack capped there)
    min_advance_m: float = 0.0002  # smallest advance between checks (the swept bound may undershoot by this)
    upright_limit_rad: float = math.radians(15.0)
    tilt_tolerance_rad: float = math.radians(1.0)
    container_roles: tuple[str, ...] = ("ingredient_bowl", "cookware")
    spill_tools: tuple[str, ...] = ("ladle", "spoon")  # model names of tools that carry liquid in a cup
    pour_primitives: tuple[str, ...] = ("pour", "add")
    grasp_capture_m: float = 0.02
    grip_width_tolerance_m: float = 0.0005  # a commanded close width and the object's width between the fingers
    grip_centring_limit_m: float = 0.005  # how far the closing fingers may push an object to centre it
    limit_tolerance: float = 1e-6  # relative: velocity/acceleration over the limit by float rounding only
    jerk_limit: float = 1000.0  # rad/s^3: placeholder, as the joint limits are (a full 2 rad/s^2 reversal in 4 ms)
    position_tolerance_rad: float = 1e-6
    food_contacts: tuple[TaskContact, ...] = FOOD_CONTACTS  # held tool - the food body it takes on (verifier's own)
    food_track_tolerance_m: float = 0.002  # a food body's sample and where the verifier has it (resting, carried)
    food_rest_float_m: float = 0.003  # a food body come to rest at most this above its surface
    food_rest_sink_m: float = 0.001  # ... and at most this into it
    food_rest_tilt_rad: float = math.radians(10.0)  # ... lying on one face: its z axis this near vertical

    def describe(self) -> str:
        below = (f", below the kitchen's {KITCHEN_MARGIN_TARGET_M * 1000:.0f} mm target"
                 if self.margin_m < KITCHEN_MARGIN_TARGET_M else "")
        kinds = sorted({c.primitive for c in self.task_contacts})
        least = min((max(c.bound_m, self.contact_margin_m) for c in self.task_contacts), default=self.margin_m)
        return (f"margin {self.margin_m * 1000:.1f} mm{below} between the arm, the gripper, held objects and "
                f"everything else ({self.self_margin_m * 1000:.1f} mm between the robot's own bodies); task contacts "
                f"(clearance.TASK_CONTACTS: {len(self.task_contacts)} pairs during {'/'.join(kinds)}) keep at least "
                f"{least * 1000:.1f} mm, "
                f"held contents upright within {math.degrees(self.upright_limit_rad):.0f} deg "
                f"(+{math.degrees(self.tilt_tolerance_rad):g} deg tolerance), "
                f"jerk <= {self.jerk_limit:g} rad/s^3; food bodies checked as obstacles resting and as part of the "
                f"held tool carried, within {self.food_track_tolerance_m * 1000:.0f} mm of their track, come to rest "
                f"on their surface within +{self.food_rest_float_m * 1000:.0f}/-{self.food_rest_sink_m * 1000:.0f} mm")


@dataclass(frozen=True)
class ClosestPair:
    moving: str
    other: str
    distance_m: float
    where: str
    contact: bool


@dataclass(frozen=True)
class PathReport:
    """What :func:`verify_path` checked: configurations, the true minimum clearance over them (m), the closest
    pair outside task contacts and inside them, blends accepted and refused, the settings."""

    checked_configurations: int
    min_clearance_m: float
    closest_margin_pair: ClosestPair | None
    closest_contact_pair: ClosestPair | None
    swept_shortfall_m: float  # the swept motion keeps every pair at least its threshold minus this (m)
    max_tilt_rad: float
    blend_budgets: tuple[float, ...]
    settings: VerifierSettings = field(default_factory=VerifierSettings)
    closest_self_pair: ClosestPair | None = None  # the robot's own bodies (held to ``self_margin_m``)
    closest_food_pair: ClosestPair | None = None  # the closest measured pair with a food body on either side
    bounded_configurations: int = 0  # path points not measured: covered by a measured one's swept bound

    @property
    def min_margin_clearance_m(self) -> float:
        """The smallest distance (m) between a moving body and the kitchen outside task contacts."""
        return self.closest_margin_pair.distance_m if self.closest_margin_pair else self.settings.measure_within_m

    @property
    def min_self_clearance_m(self) -> float:
        return self.closest_self_pair.distance_m if self.closest_self_pair else self.settings.measure_within_m

    def describe_pairs(self) -> str:
        """Which pairs bind: the closest outside task contacts, the closest task contact, the robot's own bodies."""
        parts = []
        for what, pair in (("outside task contacts", self.closest_margin_pair),
                           ("task contact", self.closest_contact_pair),
                           ("the robot's own bodies", self.closest_self_pair),
                           ("a food body", self.closest_food_pair)):
            if pair is not None:
                parts.append(f"{what}: {pair.distance_m * 1000:.2f} mm, {pair.moving} and {pair.other} at {pair.where}")
        return "; ".join(parts) or f"nothing within {self.settings.measure_within_m * 1000:.0f} mm"


def where(label: SegmentLabel, t: float) -> str:
    return f"step {label.step}, {label.operation}, primitive {label.primitive}, t={t:.2f} s"


@dataclass
class _Hold:
    name: str
    X_6O: RigidTransform  # the object in the flange frame, from the flange pose at the grasp
    upright_axis_O: np.ndarray | None  # the axis that must stay up (object frame), None: no tilt rule
    rule: str  # "container", "spill tool" or ""
    grasp_tcp: np.ndarray
    release_tcp: np.ndarray | None = None
    poured: bool = False


class Verifier:
    """Checks executed paths in one layout; build once, verify many (the model is built in the constructor)."""

    def __init__(self, layout, settings: VerifierSettings = VerifierSettings(), *, foods=()):
        """``foods``: the FoodTracks of the plan to be verified, whose bodies the first model holds (else it is
        built again holding them at the first :meth:`use_foods`)."""
        self.layout = layout
        self.settings = settings
        key = tuple(sorted((f.name, f.model_url) for f in foods))
        self.model = KitchenModel(layout, key)
        self._food_models: dict[tuple, KitchenModel] = {key: self.model}
        self.last_grip_width_m: float | None = None  # the object width between the fingers at the last grasp (m)
        self.last_grip_shift_m: float = 0.0  # how far the fingers pushed the object at the last grasp (m)

    # ------------------------------------------------------------------ grasps

    def _grasp_at(self, q: np.ndarray, poses: dict[str, RigidTransform], label: SegmentLabel, t: float,
                  width_m: float | None, opening_m: float) -> tuple[str, RigidTransform, float]:
        """(the object grasped, its pose in the flange frame as the fingers hold it, the fingers' opening m) when
        the gripper closes at q with the fingers at ``opening_m``, commanded to ``width_m`` (None: until they
        touch)."""
        m = self.model
        m.set_state(q, poses)
        m.set_opening(opening_m)
        X_WT = m.tcp_pose()
        best, best_distance = None, self.settings.grasp_capture_m
        for name in m.objects:
            X_BG = m.object_frame_in_body(name, "grasp")
            if X_BG is None:
                continue
            distance = float(np.linalg.norm((poses[name] @ X_BG).translation() - X_WT.translation()))
            if distance < best_distance:
                best, best_distance = name, distance
        if best is None:
            raise ExportError(f"{where(label, t)}: the gripper closes where no object's grasp frame is "
                              f"(none within {self.settings.grasp_capture_m * 1000:.0f} mm of the TCP)", code="E736")
        shift, closed = self._check_width(best, label, t, width_m, opening_m)
        X_WO = RigidTransform(X_WT.rotation().matrix()[:, 1] * shift) @ poses[best]  # pushed to the fingers' centre
        X_6O = m.flange_pose().inverse() @ X_WO
        return best, X_6O, closed

    def closing_width_m(self, walk: "Walk", q: np.ndarray, label: SegmentLabel, t: float) -> float:
        """The object's width (m) between the fingers when the gripper closes at q along ``walk`` (until the
        fingers touch; E736 as :meth:`Walk.event` would raise it), without changing the walk."""
        self._grasp_at(q, walk.poses, label, t, None, walk.opening_m)
        return self.last_grip_width_m

    def _check_width(self, name: str, label: SegmentLabel, t: float, width_m: float | None,
                     opening_m: float) -> tuple[float, float]:
        """Close the fingers on ``name`` (at the set state): (how far m they push it along the TCP's y to centre
        it, the opening m they hold it at).  ExportError E736 when the open fingers cut into it, the closed fingers
        miss it, or the commanded width does not match its width between the fingers."""
        m, s = self.model, self.settings
        gaps = m.finger_distances(name)
        if min(gaps) < -s.grip_width_tolerance_m:
            raise ExportError(f"{where(label, t)}: the fingers, open {opening_m * 1000:.1f} mm, cut into {name} "
                              f"({min(gaps) * 1000:.1f} mm) as the gripper closes", code="E736")
        contact = m.finger_contact(name)
        if contact is None:
            raise ExportError(f"{where(label, t)}: the closing fingers do not touch {name}: it is not between them",
                              code="E736")
        left, right = contact
        object_width = left + right
        across = m.grasp_width_m(name)
        if across is not None and object_width > across + s.grip_width_tolerance_m:
            raise ExportError(f"{where(label, t)}: the fingers stop {object_width * 1000:.1f} mm apart on {name}, "
                              f"wider than its {across * 1000:.1f} mm across its grasp frame: the grasp is not on "
                              "its grasp frame", code="E736")
        # the object spans [-right, left] along the TCP's y: the symmetric fingers push it by this to centre it (m)
        shift = 0.5 * (right - left)
        if abs(shift) > s.grip_centring_limit_m:
            raise ExportError(f"{where(label, t)}: {name} sits {abs(shift) * 1000:.1f} mm off the fingers' centre: "
                              f"closing would push it more than {s.grip_centring_limit_m * 1000:.0f} mm", code="E736")
        if width_m is not None:
            if width_m > object_width + s.grip_width_tolerance_m:
                raise ExportError(f"{where(label, t)}: the gripper closes to {width_m * 1000:.1f} mm, wider than "
                                  f"{name}'s {object_width * 1000:.1f} mm between the fingers: they would not hold it "
                                  f"(tolerance {s.grip_width_tolerance_m * 1000:.1f} mm)", code="E736")
            if width_m < object_width - s.grip_width_tolerance_m:
                raise ExportError(f"{where(label, t)}: the gripper closes to {width_m * 1000:.1f} mm, narrower than "
                                  f"{name}'s {object_width * 1000:.1f} mm between the fingers: they would press "
                                  f"{(object_width - width_m) * 1000:.1f} mm into it (tolerance "
                                  f"{s.grip_width_tolerance_m * 1000:.1f} mm)", code="E736")
        self.last_grip_width_m = object_width
        self.last_grip_shift_m = shift
        return shift, object_width if width_m is None else width_m

    def _hold_rule(self, name: str) -> tuple[np.ndarray | None, str]:
        m = self.model
        if m.roles.get(name) in self.settings.container_roles:
            return np.array([0.0, 0.0, 1.0]), "container"
        if m.model_names.get(name) in self.settings.spill_tools:
            X_BT = m.object_frame_in_body(name, "tip")
            if X_BT is not None:
                return X_BT.rotation().matrix()[:, 2], "spill tool"
        return None, ""

    # ------------------------------------------------------------------ the path

    def use_foods(self, foods) -> tuple[FoodBodyTrack, ...]:
        """Read the food tracks (E730 when malformed) and make :attr:`model` one that holds their bodies (built once
        per set of bodies; a model holding more keeps the others parked far below the kitchen)."""
        tracks = tuple(food_intervals(f) for f in foods)
        key = tuple(sorted((t.name, t.model_url) for t in tracks))
        names = set(self.model.food_names)
        if not all(name in names and self.model.food_urls[name] == url for name, url in key):
            if key not in self._food_models:
                self._food_models[key] = KitchenModel(self.layout, key)
            self.model = self._food_models[key]
        return tracks

    def walker(self, labels: tuple[SegmentLabel, ...], foods=(), segment_spans=None, memo=None) -> "Walk":
        """An incremental check along a path being built (the exporter's point selection); ``foods``: the plan's
        FoodTracks; ``segment_spans``: {segment: [first, last time s]}, which the food table needs to know which
        primitive ends at a pick-up (without it the blade keeps the margin from the food it slides under);
        ``memo``: a :class:`MeasurementMemo` shared with later walks."""
        return Walk(self, labels, self.use_foods(foods), segment_spans, memo)

    def verify_path(self, path: ExecutedPath, *, measure_blends: bool = False, memo=None) -> PathReport:
        """Check ``path``; ExportError E73x at the first violation.  ``measure_blends``: report every interior
        point's blend budget instead of refusing blends (the exporter's first pass).  ``memo``: a
        :class:`MeasurementMemo` of an earlier walk in this verifier (the exporter's point selection): a
        configuration measured there in exactly the same state is not measured again."""
        s = self.settings
        m = self.model
        points = path.points
        if not points:
            raise ExportError("nothing to verify: the path has no points", code="E738")
        for p in points:
            low = p.q < m.q_lower - s.position_tolerance_rad
            high = p.q > m.q_upper + s.position_tolerance_rad
            if np.any(low | high):
                j = int(np.argmax(low | high))
                raise note_segment(ExportError(
                    f"{where(path.segments[p.segment], p.time_s)}: joint{j + 1} at {math.degrees(p.q[j]):.2f} deg is "
                    f"outside [{math.degrees(m.q_lower[j]):.1f}, {math.degrees(m.q_upper[j]):.1f}] deg", code="E737"),
                    p.segment)
        events_at: dict[int, list] = {}
        for e in path.events:
            events_at.setdefault(e.at_point, []).append(e)
        spans: dict[int, list[float]] = {}
        for p in points:
            span = spans.setdefault(p.segment, [p.time_s, p.time_s])
            span[0], span[1] = min(span[0], p.time_s), max(span[1], p.time_s)
        walk = Walk(self, path.segments, self.use_foods(getattr(path, "foods", ())), spans, memo)
        walk.start(points[0].q, points[0].time_s, points[0].segment)
        for k, p in enumerate(points):
            try:
                if k > 0:
                    walk.commit(points[k - 1].q, p.q, points[k - 1].time_s, p.time_s, p.segment)
                for e in events_at.get(k, []):
                    release_q = next((points[x.at_point].q for x in path.events
                                      if x.action == "open" and x.at_point >= k), None)
                    walk.event(e, p.q, release_q)
            except ExportError as error:
                raise note_segment(error, p.segment)
        budgets = self.blend_budgets(path, walk.point_budget)
        if not measure_blends:
            for k, p in enumerate(points):
                if p.blend and budgets[k] < 0.0:
                    raise note_segment(ExportError(
                        f"{where(path.segments[p.segment], p.time_s)}: the controller may not blend through point {k}: "
                        "the corner it may cut leaves the checked clearance or tilt budget", code="E731"), p.segment)
        st = walk.stats
        return PathReport(checked_configurations=st.checked, min_clearance_m=st.min_distance,
                          closest_margin_pair=st.margin_pair, closest_contact_pair=st.contact_pair,
                          closest_self_pair=st.self_pair, closest_food_pair=st.food_pair,
                          swept_shortfall_m=max(0.0, st.shortfall), max_tilt_rad=st.max_tilt,
                          blend_budgets=tuple(budgets), settings=s, bounded_configurations=st.bounded)

    # ------------------------------------------------------------------ blends

    def blend_budgets(self, path: ExecutedPath, point_budget: dict) -> list[float]:
        """Per point, what is left (m) of the local slack after the corner the controller may cut when it blends
        through the point (negative: it must stop exactly).  The corner: with the move into point k covering the
        fraction f1 of its chord while it decelerates and the move out covering f2 while it accelerates (f = the
        largest |dq_j| / (2 a_j T^2), at most 1/2, T the move's planned duration), the blended path stays in
        q_k + [-f1, 0] (q_k - q_{k-1}) + [0, f2] (q_{k+1} - q_k), so no moving point leaves q_k's by more than
        sum_j R_j (f1 |dq1_j| + f2 |dq2_j|) and no body turns more than sum_j (f1 |dq1_j| + f2 |dq2_j|)."""
        points = path.points
        events = {e.at_point for e in path.events}
        a_max = self.model.a_max
        out = [-1.0] * len(points)
        if len(points) < 3:
            return out
        # each move's corner share, all moves at once: f = the largest |dq_j| / (2 a_j T^2), at most 1/2
        q = np.array([p.q for p in points], float)
        times = np.array([p.time_s for p in points], float)
        dq = np.abs(np.diff(q, axis=0))  # move k: points k -> k + 1
        duration = np.maximum(np.diff(times), 1e-6)
        f = np.minimum(0.5, np.max(dq / ((2.0 * a_max)[None, :] * (duration ** 2)[:, None]), axis=1))
        corners = (np.zeros_like(dq[1:]) + f[:-1, None] * dq[:-1]) + f[1:, None] * dq[1:]  # point k: corners[k - 1]
        for k in range(1, len(points) - 1):
            if k in events or k not in point_budget:
                continue
            slack, tilt_budget, radii = point_budget[k]
            corner = corners[k - 1]
            left = slack - float(corner @ radii)
            if tilt_budget is not None:
                left = min(left, (tilt_budget - float(np.sum(corner))) * 0.1)  # rad, scaled to be comparable
            out[k] = left
        return out


class MeasurementMemo:
    """Measurements shared between walks of one verifier (the exporter's point selection, then the check of the
    text written from it): per walk context (the model, settings, labels, food bodies and, with food bodies, the
    segment spans), the walk's own measurement table (:meth:`Walk._measure`), whose keys hold the configuration,
    time, segment and a fingerprint of the state (what is held and where, the fingers' opening, every object's
    pose, the food events), so that a configuration is only taken from it when it was measured in exactly the
    same state."""

    def __init__(self):
        self._tables: dict[tuple, dict] = {}

    def table(self, context: tuple) -> dict:
        return self._tables.setdefault(context, {})


class Walk:
    """The verifier's state along a path: where every object is, what is held, the statistics."""

    def __init__(self, verifier: Verifier, labels: tuple[SegmentLabel, ...],
                 foods: tuple[FoodBodyTrack, ...] = (), segment_spans: dict[int, list[float]] | None = None,
                 memo: MeasurementMemo | None = None):
        self.verifier = verifier
        self.model = verifier.model
        self.settings = verifier.settings
        self.labels = labels
        self.poses = dict(self.model.rest_poses)
        self.hold: _Hold | None = None
        self.opening_m = self.model.finger_opening_m  # the fingers' opening (m): fully open until a grip command
        self.stats = _Stats()
        self.point_budget: dict[int, tuple] = {}
        self.pour_segments = {i for i, lab in enumerate(labels) if lab.primitive in self.settings.pour_primitives}
        self.count = 0  # points committed so far
        # food bodies: what happens to each when (interval starts, carried samples to compare), in time order
        self.foods = {f.name: f for f in foods}
        self.segment_spans = segment_spans or {}
        pending = []
        for f in foods:
            for k, interval in enumerate(f.intervals):
                pending.append((interval.start_s, 0, f.name, k, None))
                if interval.carried:
                    pending.extend((float(f.times[i]), 1, f.name, k, i) for i in interval.samples[1:])
        self.food_pending = sorted(pending, key=lambda e: (e[0], e[3], e[1]))  # time, interval, its start first
        self.food_next = 0  # index of the next pending food event
        self.food_interval: dict[str, int] = {}  # the interval each food body is in (absent: not there yet)
        self.food_carried: dict[str, tuple[str, RigidTransform]] = {}  # carried: (by, its pose in the flange frame)
        # carried intervals that began with nothing held, for a close at that same instant to take on:
        # name -> (time s, the surface it rested on, its first carried pose)
        self.food_awaiting: dict[str, tuple[float, str, RigidTransform]] = {}
        self.pickups = {f.name: [iv.start_s for iv in f.intervals if iv.carried] for f in foods}
        self.food_radius = {name: self.model.body_radius(name) for name in self.foods}
        self._events = 0  # grip events so far (part of the state a measurement depends on)
        self._segment = 0
        self._radii_key = None  # (events, food events) the lever radii were computed for
        self._radii_now = None
        self._measured: dict[tuple, tuple] = {}  # state key -> (slack, notes, reach)
        if memo is not None:
            spans = tuple(sorted((k, tuple(v)) for k, v in self.segment_spans.items())) if self.foods else ()
            self._measured = memo.table((id(self.model), self.settings, labels, tuple(sorted(self.foods)), spans))
        self._noted: set[tuple] = set()  # keys of the configurations this walk has counted as checked
        self._state = (0, self._fingerprint())  # grip events so far and what they left (part of a measurement's key)
        self._threshold_rows: dict[tuple, tuple[float, bool]] = {}  # Walk._thresholds of task-contact candidates
        self._grasp_points: dict[str, tuple] = {}  # object -> (its pose object, its grasp point in the world, m)
        self._last_slack = math.inf  # the slack (m) of the walk's last measurement (Walk._near_within)
        self.near_queries = [0, 0]  # near-first measurements (Walk._near_measurement) asked again, decided near
        self._kept = self.stats  # the walk's own statistics (a trial chord notes into its own until committed)
        # the swept bound from the last measured configuration: (segment, metres of sweep it still covers), None
        self._reach: tuple[int, float] | None = None
        self._last_tilt: tuple[bytes, float | None] | None = None  # (q, tilt budget rad) at the last point passed
        s = self.settings
        self._contact_primitives = {c.primitive for c in (*s.task_contacts, *s.food_contacts)}
        self._object_bound_max = max([s.margin_m] + [max(c.bound_m, s.contact_margin_m) for c in
                                                     (*s.task_contacts, *s.food_contacts) if math.isfinite(c.bound_m)])

    # ------------------------------------------------------------------ food bodies

    def _food_snapshot(self):
        return (self.food_next, dict(self.food_interval), dict(self.food_carried),
                {n: self.poses[n] for n in self.foods}, dict(self.food_awaiting))

    def _food_restore(self, snapshot) -> None:
        self.food_next, self.food_interval, self.food_carried, poses = snapshot[0], dict(snapshot[1]), \
            dict(snapshot[2]), snapshot[3]
        self.food_awaiting = dict(snapshot[4])
        self.poses.update(poses)

    def _take_on_awaiting(self, q, label: SegmentLabel, t: float) -> None:
        """The gripper has closed at q: the food bodies whose carried interval began at this instant ride on what
        it holds, which must be the object they rested on (E730 otherwise)."""
        m = self.model
        for name, (start, surface, first) in list(self.food_awaiting.items()):
            if abs(start - t) > 1e-7:
                continue
            if self.hold.name != surface:
                raise ExportError(f"{where(label, t)}: food body {name}, resting on {surface}, is taken on when the "
                                  f"gripper closes on {self.hold.name}", code="E730")
            del self.food_awaiting[name]
            self.food_carried[name] = (self.hold.name, m.flange_pose(q).inverse() @ first)
            self.poses[name] = first

    def _no_food_awaiting_by(self, label: SegmentLabel, t: float) -> None:
        """E730 for a body whose carried interval began before ``t`` with nothing closing on it at that instant."""
        for name, (start, _, _) in self.food_awaiting.items():
            if t > start + 1e-7:
                raise ExportError(f"{where(label, t)}: food body {name} is carried (from t={start:.2f} s) while the "
                                  "gripper holds nothing", code="E730")

    def _next_food_time(self) -> float:
        return self.food_pending[self.food_next][0] if self.food_next < len(self.food_pending) else math.inf

    def _food_events(self, q, label: SegmentLabel, t: float) -> None:
        """Apply every food event due by time ``t`` with the arm at q (the chord stops at each event's time)."""
        s, m = self.settings, self.model
        if self.food_awaiting:
            self._no_food_awaiting_by(label, t)
        while self.food_next < len(self.food_pending) and self.food_pending[self.food_next][0] <= t + 1e-7:
            _, kind, name, k, index = self.food_pending[self.food_next]
            self.food_next += 1
            track = self.foods[name]
            interval = track.intervals[k]
            radius = self.food_radius[name]
            if kind == 1:  # a carried sample: where the verifier has it, riding on the held tool
                by, X_6F = self.food_carried[name]
                expected = m.flange_pose(q) @ X_6F
                off = pose_deviation_m(expected, track.pose(index), radius)
                if off > s.food_track_tolerance_m:
                    raise ExportError(f"{where(label, t)}: food body {name} is {off * 1000:.1f} mm away from where "
                                      f"it rides on {by} (tolerance {s.food_track_tolerance_m * 1000:.0f} mm): it "
                                      "jumps off the tool", code="E730")
                continue
            self.food_interval[name] = k
            first = track.pose(interval.samples[0])
            if interval.carried:
                if self.hold is None:
                    if k == 0 or abs(interval.start_s - t) > 1e-7:
                        raise ExportError(f"{where(label, t)}: food body {name} is carried while the gripper holds "
                                          "nothing", code="E730")
                    # at this instant: a close at the same time may take it on (Walk._take_on_awaiting)
                    self.food_awaiting[name] = (interval.start_s, track.intervals[k - 1].surface, first)
                    continue
                self.food_carried[name] = (self.hold.name, m.flange_pose(q).inverse() @ first)
                self.poses[name] = first
                continue
            self.food_carried.pop(name, None)
            if interval.surface not in m.roles or m.roles[interval.surface] == FOOD_ROLE:
                raise ExportError(f"{where(label, t)}: food body {name} rests on {interval.surface!r}, which is no "
                                  "object of the layout", code="E730")
            for i in interval.samples[1:]:
                off = pose_deviation_m(first, track.pose(i), radius)
                if off > s.food_track_tolerance_m:
                    raise ExportError(f"{where(label, t)}: food body {name} moves (its sample at "
                                      f"t={track.times[i]:.2f} s) {off * 1000:.1f} mm while it rests on {interval.surface} (tolerance "
                                      f"{s.food_track_tolerance_m * 1000:.0f} mm)", code="E730")
            self.poses[name] = first
            how = "comes to rest" if k == 0 else "is let go"
            tilt = math.acos(min(1.0, abs(float(first.rotation().matrix()[2, 2]))))
            if tilt > s.food_rest_tilt_rad:
                raise ExportError(f"{where(label, t)}: food body {name} {how} on {interval.surface} tilted "
                                  f"{math.degrees(tilt):.0f} deg off either face (at most "
                                  f"{math.degrees(s.food_rest_tilt_rad):.0f} deg)", code="E730")
            m.set_state(q, self._poses_now(q), self._moving())
            gap = m.distance_between(name, interval.surface)
            if gap > s.food_rest_float_m:
                raise ExportError(f"{where(label, t)}: food body {name} {how} {gap * 1000:.1f} mm above "
                                  f"{interval.surface} (at most {s.food_rest_float_m * 1000:.0f} mm): it floats",
                                  code="E730")
            if gap < -s.food_rest_sink_m:
                raise ExportError(f"{where(label, t)}: food body {name} {how} {-gap * 1000:.1f} mm into "
                                  f"{interval.surface} (at most {s.food_rest_sink_m * 1000:.0f} mm): it sinks in",
                                  code="E730")

    def _moving(self) -> tuple[str, ...]:
        """The objects that move with the hand now: the held one and the food bodies carried on it."""
        return (self.hold.name, *self.food_carried) if self.hold is not None else ()

    def _poses_now(self, q) -> dict:
        """Every free object's pose with the arm at q: the held one and the food carried on it where they ride."""
        m, hold, poses = self.model, self.hold, self.poses
        if hold is not None:
            poses[hold.name] = m.flange_pose(q) @ hold.X_6O
        for name, (by, X_6F) in self.food_carried.items():
            if hold is None or hold.name != by:
                raise ExportError(f"food body {name} is carried by {by}, which the gripper no longer holds: it would "
                                  "fall", code="E730")
            poses[name] = m.flange_pose(q) @ X_6F
        return poses

    def _radii(self) -> np.ndarray:
        """The lever radii (m per rad, :meth:`KitchenModel.lever_radii`) of what moves now: the arm, the held object
        and the food carried on it, which change only at grip and food events (kept per event count)."""
        key = (self._events, self._food_state())
        if self._radii_key != key:
            hold = self.hold
            self._radii_now = self.model.lever_radii(hold.name if hold else None, hold.X_6O if hold else None,
                                                     self._carried_radii())
            self._radii_key = key
        return self._radii_now

    def _food_state(self) -> tuple:
        """What the food bodies' state depends on: the food events applied, and where each carried body rides (a
        pick-up's pose in the flange frame comes from the arm's configuration when the chord reached it)."""
        if self.food_awaiting:
            return (self.food_next, tuple(sorted(self.food_awaiting)),
                    *((name, by, X.GetAsMatrix34().tobytes()) for name, (by, X) in sorted(self.food_carried.items())))
        if not self.food_carried:
            return (self.food_next,)
        return (self.food_next, *((name, by, X.GetAsMatrix34().tobytes())
                                  for name, (by, X) in sorted(self.food_carried.items())))

    def _carried_radii(self):
        return tuple((name, X_6F) for name, (_, X_6F) in self.food_carried.items())

    def _taken_on(self, food: str, segment: int) -> bool:
        """Whether the held tool takes ``food`` on at the end of ``segment`` (a pick-up within its time span)."""
        span = self.segment_spans.get(segment)
        return span is not None and any(span[0] - 1e-7 <= t <= span[1] + 1e-7 for t in self.pickups.get(food, ()))

    def start(self, q, t: float, segment: int) -> None:
        self.point_budget[0] = self._budget(q, self.labels[segment], t, segment)

    def try_chord(self, qa, qb, ta: float, tb: float, segment: int) -> None:
        """Check the chord without committing it (ExportError when it fails); a passing trial is kept for
        :meth:`commit` of the same chord."""
        saved = self.stats
        self.stats = _Stats()
        before = self._food_snapshot()
        reach, last_tilt = self._reach, self._last_tilt
        try:
            result = self._bounded(qa, qb, tb, segment) or self._chord(qa, qb, ta, tb, segment)
            self._trial = ((qa.tobytes(), qb.tobytes(), ta, tb, segment), self.stats, result, self._food_snapshot(),
                           self._reach, self._last_tilt)
        finally:
            self.stats = saved
            self._food_restore(before)
            self._reach, self._last_tilt = reach, last_tilt

    def commit(self, qa, qb, ta: float, tb: float, segment: int) -> None:
        self.count += 1
        trial = getattr(self, "_trial", None)
        if trial is not None and trial[0] == (qa.tobytes(), qb.tobytes(), ta, tb, segment):
            self.stats.merge(trial[1])
            self.point_budget[self.count] = trial[2]
            self._food_restore(trial[3])
            self._reach, self._last_tilt = trial[4], trial[5]
            return
        self.point_budget[self.count] = self._bounded(qa, qb, tb, segment) or self._chord(qa, qb, ta, tb, segment)

    def _fingerprint(self) -> bytes:
        """What a measurement depends on besides the configuration that only grip events change: the object
        held and its grasp, the fingers' opening, and every object's pose but the held one's (which follows q)."""
        hold = self.hold
        parts = [repr(self.opening_m).encode()]
        if hold is not None:
            parts += [hold.name.encode(), hold.X_6O.GetAsMatrix34().tobytes()]
        for name in sorted(self.poses):
            if hold is None or name != hold.name:
                parts += [name.encode(), self.poses[name].GetAsMatrix34().tobytes()]
        return b"\0".join(parts)

    def event(self, e, q, release_q=None) -> None:
        try:
            self._event(e, q, release_q)
        finally:
            self._state = (self._events, self._fingerprint())

    def _event(self, e, q, release_q=None) -> None:
        v, m = self.verifier, self.model
        self._events += 1  # what is held, where objects lie and the fingers' opening may change
        self._reach = None
        label = self.labels[e.segment]
        if e.action == "close":
            if self.hold is not None:
                raise ExportError(f"{where(label, e.time_s)}: the gripper closes while holding {self.hold.name}",
                                  code="E736")
            name, X_6O, closed = v._grasp_at(q, self.poses, label, e.time_s, e.width_m, self.opening_m)
            axis, rule = v._hold_rule(name)
            release = m.tcp_pose(release_q).translation() if release_q is not None else None
            self.hold = _Hold(name, X_6O, axis, rule, m.tcp_pose(q).translation(), release)
            self.opening_m = closed
            if self.food_awaiting:
                self._take_on_awaiting(q, label, e.time_s)
        else:
            opening = m.finger_opening_m if e.width_m is None else e.width_m
            if not 0.0 <= opening <= m.finger_opening_m + 1e-9:
                raise ExportError(f"{where(label, e.time_s)}: the gripper opens to {opening * 1000:.1f} mm, outside "
                                  f"its range 0..{m.finger_opening_m * 1000:.1f} mm", code="E736")
            if self.hold is not None:
                self.poses[self.hold.name] = m.flange_pose(q) @ self.hold.X_6O
                m.set_state(q, self.poses)
                m.set_opening(opening)
                gap = min(m.finger_distances(self.hold.name))
                if gap < 0.0:
                    raise ExportError(f"{where(label, e.time_s)}: the gripper opens to {opening * 1000:.1f} mm, "
                                      f"not clear of {self.hold.name} ({gap * 1000:.1f} mm): it would not let go",
                                      code="E736")
            self.opening_m = opening
            self.hold = None

    def _budget(self, q, label, t, segment):
        self._segment = segment
        hold = self.hold
        next_pours = (segment + 1) in self.pour_segments and label.primitive not in self.settings.pour_primitives
        slack = self._measure(q, label, t)
        tilt = self._tilt(q, label, next_pours)
        radii = self._radii()
        self._last_tilt = (np.asarray(q, float).tobytes(), tilt[0] if tilt is not None else None)
        return slack, (tilt[0] if tilt is not None else None), radii

    # ------------------------------------------------------------------ one straight joint move

    def _thresholds(self, contact: Contact, label: SegmentLabel, p_WT) -> tuple[float, bool]:
        """(the bound for this pair now (m), whether it is a task contact): the pair's entry in the task-contact
        table for the primitive being executed, else the margin.  Which object is grasped (for the fingers'
        contacts) the verifier decides itself: the object whose grasp frame is within ``contact_zone_m`` of the
        TCP, measured in its own model."""
        s = self.settings
        obj = contact.other_object
        if contact.other_is_robot:
            return s.self_margin_m, False  # the robot against itself (and the held object against the arm)
        if obj is None:
            return s.margin_m, False
        if contact.moving_is_held:
            moving = "held"
        elif contact.moving.startswith("hand::"):
            moving = "gripper"
        else:
            return s.margin_m, False  # the arm's links are never in a task contact
        grasped = moving == "gripper" and self._grasped(obj, p_WT)
        key = (moving, obj, grasped, label.primitive, self._segment, self.hold.name if self.hold is not None else None)
        known = self._threshold_rows.get(key)
        if known is None:
            known = self._threshold_rows[key] = self._task_threshold(moving, obj, grasped, label)
        return known

    def _grasped(self, obj: str, p_WT) -> bool:
        """Whether object ``obj``'s grasp frame is within ``contact_zone_m`` of the TCP (``p_WT()``, m); its grasp
        point in the world is kept while the object lies at the same pose (object)."""
        m = self.model
        if obj not in m.objects:
            return False
        X_BG = m.object_frame_in_body(obj, "grasp")
        if X_BG is None:
            return False
        pose = self.poses[obj]
        known = self._grasp_points.get(obj)
        if known is None or known[0] is not pose:
            known = self._grasp_points[obj] = (pose, (pose @ X_BG).translation())
        offset = known[1] - p_WT()
        return math.sqrt(float(offset.dot(offset))) <= self.settings.contact_zone_m  # np.linalg.norm's sum

    def _task_threshold(self, moving: str, obj: str, grasped: bool, label: SegmentLabel) -> tuple[float, bool]:
        """:meth:`_thresholds` of the held object or the gripper (``moving``) against object ``obj``, in the
        segment being walked, with what is held now."""
        s, m = self.settings, self.model
        held = self.hold.name if self.hold is not None else None
        if m.roles.get(obj) == FOOD_ROLE and moving == "held" and self._taken_on(obj, self._segment):
            for row in s.food_contacts:
                if row.primitive == label.primitive and row.moving == "held" and TAKEN_ON in row.others and (
                        ANY in row.held or m.roles.get(held) in row.held or m.model_names.get(held) in row.held):
                    return max(row.bound_m, s.contact_margin_m) if math.isfinite(row.bound_m) else -math.inf, True
        entry = task_contact_bound(label.primitive, moving, m.roles.get(held), m.model_names.get(held),
                                   m.roles.get(obj), grasped, table=s.task_contacts)
        if entry is None:
            return s.margin_m, False
        return max(entry.bound_m, s.contact_margin_m), True

    def _measure(self, q, label, t):
        """slack (m) at q: min over pairs of distance - threshold.  A pair whose both sides move (the robot's own
        bodies, the held object and the arm) is not halved: its distance changes by at most the travel of the later
        body in the frame of the earlier, which only the joints between them cause, each by at most its lever radius,
        so by no more than the sweep that bounds a moving body against the kitchen (as :meth:`_reach_of` reads it).

        A configuration measured before in the same state (the same q, time, segment, events and food events so
        far: a chord's start is the previous chord's end, and the exporter's trial chords share their start and
        are committed again) is not measured again: its pairs are noted again from :attr:`_measured`."""
        m, s = self.model, self.settings
        hold = self.hold
        if self.foods:
            self._food_events(q, label, t)
        key = (np.asarray(q, float).tobytes(), t, self._segment, self._state, self._food_state(),
               hold.poured if hold is not None else None)
        known = self._measured.get(key)
        if known is not None and known[3] is not None and not self._kinds_within(known[3], label):
            known = None  # its pairs were asked for within a distance this walk's minima do not allow: again
        if known is not None:
            slack, notes, reach, _ = known
            self._last_slack = slack
            if key not in self._noted:  # measured by an earlier walk sharing the memo: checked here all the same
                self._noted.add(key)
                self.stats.checked += 1
            for c, is_contact, food in notes:
                self.stats.note(c, is_contact, label, t)
                if food:
                    self.stats.note_food(c, is_contact, label, t)
            self._reach = (self._segment, reach)
            return slack
        notes = []
        poses = self._poses_now(q)
        m.set_state(q, poses, self._moving())
        m.set_opening(self.opening_m)
        tcp = []

        def p_WT() -> np.ndarray:  # the TCP's position, computed when a gripper pair asks for it
            if not tcp:
                tcp.append(m.tcp_pose().translation())
            return tcp[0]

        held, carried = (hold.name if hold else None), tuple(self.food_carried)
        st = self.stats
        st.checked += 1
        near = self._near_within(label)
        measured = None
        if near is not None:
            measured = self._near_measurement(m.contacts(held, near, carried), label, p_WT, near)
            self.near_queries[measured is not None] += 1
        if measured is not None:
            slack, notes, reach = measured
            for c, is_contact, food in notes:
                st.note(c, is_contact, label, t)
                if food:
                    st.note_food(c, is_contact, label, t)
            return self._keep_measurement(key, slack, notes, reach, near)
        contacts = m.contacts(held, s.measure_within_m, carried)
        slack = s.measure_within_m - s.margin_m
        for c in contacts:
            threshold, is_contact = self._thresholds(c, label, p_WT)
            if threshold == -math.inf:
                continue  # a pair the food table leaves unmeasured (the blade sliding in under the food body)
            gap = c.distance_m - threshold
            st.note(c, is_contact, label, t)
            food = bool(self.foods) and (c.other_object in self.foods or c.moving.split("::")[0] in self.foods)
            if food:
                st.note_food(c, is_contact, label, t)
            if c.distance_m < threshold:
                kind = "task contact" if is_contact else "margin"
                raise ExportError(f"{where(label, t)}: {c.moving} is {c.distance_m * 1000:.2f} mm from {c.other} "
                                  f"({kind} {threshold * 1000:.1f} mm)", code="E731")
            notes.append((c, is_contact, food))
            slack = min(slack, gap)
        return self._keep_measurement(key, slack, notes, self._reach_of(notes, label), None)

    def _keep_measurement(self, key, slack: float, notes, reach: float, near: float | None) -> float:
        """Remember a measurement (slack m, notes, reach m, the distance its pairs were asked within when less than
        ``measure_within_m``, else None) under its state key; returns the slack."""
        self._reach = (self._segment, reach)
        self._last_slack = slack
        if len(self._measured) >= MEASURED_KEPT:
            self._measured.clear()
        if MEASURED_KEPT:
            self._measured[key] = (slack, tuple(notes), reach, near)
            self._noted.add(key)
        return slack

    def _kinds_within(self, near: float, label: SegmentLabel) -> bool:
        """Whether the walk's closest pair of every kind a pair may be of here (outside task contacts, the robot's
        own bodies, a task contact in a primitive with some, a food body once one is in the kitchen) is at most
        ``near`` (m) apart: then a pair farther than ``near`` can change none of them (a pair replaces the closest of
        its kind only when it is closer), nor the minima :meth:`_reach_of` reads."""
        kept = self._kept
        kinds = [kept.margin_pair, kept.self_pair]
        if label.primitive in self._contact_primitives:
            kinds.append(kept.contact_pair)
        if self.foods and self.food_interval:
            kinds.append(kept.food_pair)
        return all(pair is not None and pair.distance_m <= near for pair in kinds)

    def _near_within(self, label: SegmentLabel) -> float | None:
        """The distance (m) to ask the pairs within first (:meth:`_near_measurement`), None: ask within
        ``measure_within_m`` at once.  Near only where the last measurement was close to something (else the near
        answer rarely decides, and the query is paid twice) and the walk's minima allow it."""
        near = NEAR_WITHIN_M
        if not near or near >= self.settings.measure_within_m or self._last_slack > NEAR_ATTEMPT_SLACK_M:
            return None
        return near if self._kinds_within(near, label) else None

    def _near_measurement(self, contacts, label: SegmentLabel, p_WT, near: float):
        """(slack m, notes, reach m) from ``contacts``, the pairs within ``near`` (m) only, when they decide the
        measurement exactly as every pair within ``measure_within_m`` would; None otherwise (ask again within
        ``measure_within_m``).  A pair not among them is farther than ``near``, so its gap is more than ``near`` less
        the largest bound a pair may have, and its term of the reach more than ``near`` less the largest need
        (:meth:`_reach_terms`): when the slack and the reach found are at most those, no such pair changes them;
        :meth:`_kinds_within` (checked before asking) makes sure none changes a minimum.  A pair within its bound
        (refused: the whole query names the first in its order) or two pairs at the same distance (which is noted
        first decides which the report names) are left to the whole query as well."""
        s = self.settings
        slack = s.measure_within_m - s.margin_m
        notes, distances = [], set()
        foods = self.foods
        for c in contacts:
            threshold, is_contact = self._thresholds(c, label, p_WT)
            if threshold == -math.inf:
                continue
            if c.distance_m < threshold or c.distance_m in distances:
                return None
            distances.add(c.distance_m)
            food = bool(foods) and (c.other_object in foods or c.moving.split("::")[0] in foods)
            notes.append((c, is_contact, food))
            slack = min(slack, c.distance_m - threshold)
        if slack > near - max(s.self_margin_m, self._object_bound_max):
            return None
        raw, need_max = self._reach_terms(notes, label)
        if raw > 0.0 and raw > near - need_max:
            return None
        return slack, notes, max(raw, 0.0)

    def _reach_of(self, notes, label: SegmentLabel) -> float:
        """The reach (m) of :meth:`_reach_terms`, at least 0."""
        return max(self._reach_terms(notes, label)[0], 0.0)

    def _reach_terms(self, notes, label: SegmentLabel) -> tuple[float, float]:
        """(the reach before it is taken at least 0, the largest need a pair's term may have: its distance less
        that is its term; m).  How far (m of swept motion, :meth:`KitchenModel.lever_radii`) from the configuration just measured every
        pair provably stays at or above both its bound and the closest distance of its kind noted so far (outside
        task contacts, in one, the robot's own bodies, a food body), within the same primitive and hold state.

        A configuration closer than that to the measured one (the swept motion of the chords from it) can neither
        fail a check nor change a reported minimum, so it need not be measured (:meth:`_bounded`).  A pair's distance
        changes by at most the sweep: a moving body against the kitchen by its own travel; two of the robot's own
        bodies (or the held object and the arm) by the travel of the later one in the frame of the earlier, which
        only the joints between them cause, each by at most its lever radius (the radii bound every point beyond
        their joint), so by no more than the sweep either; a pair not measured (farther than
        ``measure_within_m``) is at least that far; a pair that may change its kind along the way (the gripper or
        held object against an object, in a primitive with task contacts) keeps the largest of the bounds and
        minima it may have.  The minima are the walk's own (committed) ones, which only decrease."""
        s, kept = self.settings, self._kept
        within = s.measure_within_m

        def least(pair) -> float:
            return within if pair is None else min(pair.distance_m, within)

        margin = max(s.margin_m, least(kept.margin_pair))
        own = max(s.self_margin_m, least(kept.self_pair))
        tasks = label.primitive in self._contact_primitives
        either = max(margin, self._object_bound_max, least(kept.contact_pair)) if tasks else margin
        food = least(kept.food_pair) if self.food_interval else 0.0
        reach = min(within - max(either, food), within - own)
        for c, _, is_food in notes:
            if c.other_is_robot:
                reach = min(reach, c.distance_m - own)
                continue
            need = either if (c.moving_is_held or c.moving.startswith("hand::")) else margin
            if is_food:
                need = max(need, food)
            reach = min(reach, c.distance_m - need)
        return reach, max(own, either, food)

    def _bounded(self, qa, qb, tb: float, segment: int):
        """The chord qa -> qb covered by the swept bound of the last measured configuration (:meth:`_cover`), when
        the walk's last point is qa; None otherwise."""
        last = self._last_tilt
        if last is None or last[0] != np.asarray(qa, float).tobytes():
            return None
        return self._cover(np.asarray(qa, float), qb, tb, segment, last[1])

    def _cover(self, q, qb, tb: float, segment: int, tilt_budget: float | None):
        """The rest of a chord, q -> qb, covered by the swept bound of the last measured configuration
        (:meth:`_reach_of`): qb's budget (a lower bound on its slack, its tilt budget, the lever radii) without
        measuring it, or None when the bound does not cover it (another primitive, a food event on the way, farther
        than the bound reaches, or a tilt budget at q smaller than the turn to qb).  Held contents' tilt is still
        computed at qb (the report's largest tilt)."""
        reach = self._reach
        if not BOUND_SKIPS or reach is None or reach[0] != segment or (
                self.foods and self._next_food_time() <= tb + 1e-7):
            return None
        dq = np.asarray(qb, float) - q
        radii = self._radii()
        sweep = float(np.abs(dq) @ radii)
        if sweep > reach[1]:
            return None
        s, hold, label = self.settings, self.hold, self.labels[segment]
        if hold is not None and hold.rule == "container" and label.primitive in s.pour_primitives:
            hold.poured = True
        next_pours = (segment + 1) in self.pour_segments and label.primitive not in s.pour_primitives
        tilt = self._tilt(qb, label, next_pours)
        if tilt is not None and (tilt_budget is None or tilt_budget < float(np.sum(np.abs(dq))) or tilt[0] < 0.0):
            return None  # the tilt budget at q does not cover the turn to qb: measured and checked by _chord
        self._segment = segment
        self._reach = (segment, reach[1] - sweep)
        self._last_tilt = (np.asarray(qb, float).tobytes(), tilt[0] if tilt is not None else None)
        self.stats.bounded += 1
        return reach[1] - sweep, (tilt[0] if tilt is not None else None), radii

    def _tilt(self, q, label: SegmentLabel, next_segment_pours: bool):
        """(tilt budget left, tilt) (rad), None when no tilt rule applies."""
        hold = self.hold
        if hold is None or hold.upright_axis_O is None:
            return None
        s = self.settings
        if hold.rule == "container" and label.primitive in s.pour_primitives:
            return None
        if hold.rule == "container" and getattr(hold, "poured", False):
            return None
        if hold.rule == "spill tool" and not next_segment_pours:
            return None
        X_WO = self.model.flange_pose(q) @ hold.X_6O
        z = X_WO.rotation().matrix() @ hold.upright_axis_O
        tilt = math.acos(max(-1.0, min(1.0, float(z[2]))))
        self.stats.max_tilt = max(self.stats.max_tilt, tilt)
        return s.upright_limit_rad + s.tilt_tolerance_rad - tilt, tilt

    def _chord(self, qa, qb, ta: float, tb: float, segment: int):
        """Check the straight joint move qa -> qb continuously; returns the end point's budget."""
        s = self.settings
        hold = self.hold
        label = self.labels[segment]
        pour_segments = self.pour_segments
        if hold is not None and hold.rule == "container" and label.primitive in s.pour_primitives:
            hold.poured = True
        next_pours = (segment + 1) in pour_segments and label.primitive not in s.pour_primitives
        self._segment = segment
        dq = qb - qa
        turn = float(np.sum(np.abs(dq)))  # rad per unit
        u = 0.0
        st = self.stats
        carried = None
        while True:
            q = qa + u * dq
            t = ta + u * (tb - ta)
            slack = self._measure(q, label, t)
            if carried != tuple(self.food_carried):  # a food body taken on or let go: the moving bodies change
                carried = tuple(self.food_carried)
                radii = self._radii()
                sweep = float(np.abs(dq) @ radii)  # m per unit of the chord parameter
            du = 1.0
            if sweep > 0.0:
                advance = max(slack, s.min_advance_m)
                du = advance / sweep
                st.shortfall = max(st.shortfall, advance - slack)
            tilt = self._tilt(q, label, next_pours)
            if tilt is not None:
                budget, value = tilt
                if budget < 0.0:
                    what = "held container" if hold.rule == "container" else "cup of the held"
                    raise ExportError(f"{where(label, t)}: {what} {hold.name} is tilted {math.degrees(value):.1f} deg "
                                      f"(limit {math.degrees(s.upright_limit_rad):.0f} deg)", code="E735")
                if turn > 0.0:
                    du = min(du, max(budget, math.radians(0.05)) / turn)
            if u >= 1.0:
                self._last_tilt = (np.asarray(qb, float).tobytes(), tilt[0] if tilt is not None else None)
                return slack, (tilt[0] if tilt is not None else None), radii
            if u + du >= 1.0:  # the advancement reaches the end: it need not be measured if the bound covers it
                covered = self._cover(q, qb, tb, segment, tilt[0] if tilt is not None else None)
                if covered is not None:
                    return covered
            u_next = min(1.0, u + du)
            t_food = self._next_food_time()
            if tb > ta and t_food < ta + u_next * (tb - ta):  # stop where a food body appears, is taken on, lands
                u_next = max(min(u_next, (t_food - ta) / (tb - ta)), u)
            u = u_next


@dataclass
class _Stats:
    checked: int = 0
    bounded: int = 0  # chords (their end configurations) covered by the swept bound of a measured one
    min_distance: float = math.inf
    margin_pair: ClosestPair | None = None  # closest pair held to the margin (a moving body and the kitchen)
    contact_pair: ClosestPair | None = None  # closest task contact
    self_pair: ClosestPair | None = None  # closest pair of the robot's own bodies (and the held object and the arm)
    food_pair: ClosestPair | None = None  # closest measured pair with a food body on either side
    shortfall: float = 0.0
    max_tilt: float = 0.0

    def _keep(self, kind: str, pair: ClosestPair) -> None:
        current = getattr(self, kind)
        if current is None or pair.distance_m < current.distance_m:
            setattr(self, kind, pair)

    def merge(self, other: "_Stats") -> None:
        self.checked += other.checked
        self.bounded += other.bounded
        self.min_distance = min(self.min_distance, other.min_distance)
        for kind in ("margin_pair", "contact_pair", "self_pair", "food_pair"):
            if getattr(other, kind) is not None:
                self._keep(kind, getattr(other, kind))
        self.shortfall = max(self.shortfall, other.shortfall)
        self.max_tilt = max(self.max_tilt, other.max_tilt)

    def note_food(self, c: Contact, is_contact: bool, label: SegmentLabel, t: float) -> None:
        if self.food_pair is None or c.distance_m < self.food_pair.distance_m:
            self.food_pair = ClosestPair(c.moving, c.other, c.distance_m, where(label, t), is_contact)

    def note(self, c: Contact, is_contact: bool, label: SegmentLabel, t: float) -> None:
        if c.distance_m < self.min_distance:
            self.min_distance = c.distance_m
        kind = "contact_pair" if is_contact else "self_pair" if c.other_is_robot else "margin_pair"
        current = getattr(self, kind)
        if current is not None and current.distance_m <= c.distance_m:
            return
        setattr(self, kind, ClosestPair(c.moving, c.other, c.distance_m, where(label, t), is_contact))
