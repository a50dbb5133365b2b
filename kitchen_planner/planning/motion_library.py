"""The motion library (the paper's Table 4): operations -> primitives with key poses relative to object frames.

Each executable :class:`kitchen_planner.planning.objects.ResolvedTask` becomes a tuple of
:class:`Primitive` values: grab, release, move, pour, add, mix, flip, cover (a lid lowered onto a
rim or lifted off it), wait and change, and ``food`` events (:class:`FoodEvent`: a batter poured on the hot plate
becomes a pancake body, a turner's blade takes it on, it lands turned over or served; planning/food.py).
Motion primitives carry :class:`KeyPose` targets given relative to a
named frame of an object (``grasp``, ``rim``, ``spout``, ``centre``, ``handle``,
``tip``), so the same library plans in every layout.  This module is
Drake-free: the planner turns key poses into inverse kinematics problems.

Conventions: offsets are in metres, in world axes (``+z`` up) added to the
reference frame's origin, except ``approach_m``, which backs off along the
reference frame's own z axis (the approach direction of a ``grasp`` frame).
Angles are radians.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

from kitchen_planner.planning.objects import (COVER_OPERATIONS, FLIP_OPERATIONS, HEATER_OPERATIONS, MIXING_OPERATIONS,
                                             MOVING_OPERATIONS, OPERATIONS_WITHOUT_MOTION, SEASONING_OPERATIONS,
                                             TRANSFER_OPERATIONS, WAIT_OPERATIONS, ResolvedTask, is_prerequisite,
                                             lid_moves, planning_table)
from kitchen_planner.planning.drain import DRAIN_OPERATIONS, drain_motion
from kitchen_planner.planning.emptying import SLIDE_TILT_RAD, emptying_way, pouring_frame, slide_height_m
from kitchen_planner.planning.skimming import SKIM_OPERATIONS
from kitchen_planner.planning.tool_work import ToolWork, tool_work
from kitchen_planner.types import SkippedTask

#: Held liquid containers stay within this tilt of upright until they pour (rad).
UPRIGHT_LIMIT_RAD = math.radians(15.0)
#: Planned poses and paths keep held contents this much inside :data:`UPRIGHT_LIMIT_RAD` (rad), so that what is
#: executed (checked continuously by the verifier, which measures the same axes of the grasp as it closed) stays
#: strictly within the limit.
UPRIGHT_MARGIN_RAD = math.radians(0.5)
#: A ladle carrying liquid keeps its cup (tip frame z) this level (rad).
LADLE_CARRY_TILT_RAD = UPRIGHT_LIMIT_RAD - UPRIGHT_MARGIN_RAD
#: Tilt of a container (or ladle) while pouring (rad).
POUR_TILT_RAD = math.radians(95.0)
#: Tolerance around the pour tilt (rad).
POUR_TILT_TOLERANCE_RAD = math.radians(12.0)
#: A held tool's axis stays within this angle of vertical while working (rad).
TOOL_VERTICAL_LIMIT_RAD = math.radians(25.0)
#: Height above a rim for transit targets of a held container's spout (m).
ABOVE_RIM_M = 0.08
#: A held container carried over a target keeps its bottom (its centre frame) at least this far above the target's
#: rim (m): a deep pot's spout then goes higher than ABOVE_RIM_M (its bottom would otherwise meet the plate).
BOTTOM_ABOVE_RIM_M = 0.03
#: Height above a rim for a held tool's tip before it goes in (m).
TIP_ABOVE_RIM_M = 0.04
#: Back-off along the grasp approach axis before grasping and after releasing (m).
APPROACH_M = 0.06
#: Lift after grasping, before transit (m): high enough that a lifted bowl clears its neighbours' rims by the
#: 10 mm margin on the way (at 0.06 m no path carries the pancake's first bowl over the mixing bowl's rim).
LIFT_M = 0.10
#: Lift of a tool after grasping (m): tools lie flat, their neighbours are low.
TOOL_LIFT_M = 0.06
#: Height of a turner's tip frame above the cooking surface when it works over food tracked as contents only, with
#: no body (m).
TURNER_UNDER_M = 0.032
#: The model turner's blade is this thick (m; tools/generate_models.py): food it carries rests on its top face.
TURNER_BLADE_THICKNESS_M = 0.004
#: Height of a turner's tip frame (the blade's mid-plane; the model blade is 4 mm thick) above the surface when it
#: slides in between a food body and the surface (m), the blade within TURNER_SLIDE_TILT_RAD of level.  Lower is
#: refused by the hand's 10 mm margin from the hot plate's lip: the model turner's handle runs only 16 mm above its
#: blade, and the gripper holds it 0.136 m behind the blade's centre, over the lip (IK finds no pose at 8 mm within
#: 5 deg, or 10 mm within 8 deg, of level).  Measured in the README's composed kitchen: the blade's centre 15 mm
#: above the surface (IK's tolerance), tilted 3.5 deg, its lowest corner 10 mm above it.
TURNER_SLIDE_M = 0.012
#: Position tolerance of the sliding blade's centre (m).
TURNER_SLIDE_TOLERANCE_M = 0.002
#: The sliding blade's normal stays within this angle of vertical (rad): a 0.08 m blade tilted 10 deg has its edges
#: 6.9 mm above and below its centre (the planner keeps them 2.5 mm off the surface).
TURNER_SLIDE_TILT_RAD = math.radians(10.0)
#: Height of the turner's tip above the surface when it has lifted food off it (m).
TURNER_LIFT_M = 0.07
#: The turned-over blade's normal is within this angle of straight down (rad): the blade turns past
#: vertical (>= 110 deg), not a full 180 deg, because the VP-6242's wrist cannot roll a tool grasped
#: from above by 180 deg over the hot plate (the turner is held with the TCP's z axis along the blade's normal, so a
#: 180 deg turn about any horizontal axis points the gripper straight up: IK finds no configuration at 35 deg).
#: The food body on the blade is carried through that turn; past vertical it falls off onto its other face, so it
#: lands turned over by 180 deg (food.landing_pose).
FLIP_FROM_DOWN_RAD = math.radians(70.0)
#: Height of a turner's tip above the destination's centre when it carries food there and tilts (m): its handle
#: then clears tools lying beside the destination by the 10 mm margin.
TRANSFER_HEIGHT_M = 0.10
#: Height above the cooking surface at which the turner turns the food over (m).
FLIP_HEIGHT_M = 0.16
#: A ladle's handle may rise this much from horizontal while its cup stays level (rad): the cup of a real
#: ladle is bent against its handle; the model's straight shaft needs it to clear a bowl's rim.
LADLE_HANDLE_ELEVATION_RAD = math.radians(30.0)
#: Height of a ladle's tip above a container's centre frame (its inner floor) when it scoops (m): 0.07 above the
#: frame when the mixing bowl's centre sat 4 mm below its floor, the same dip from the floor.
LADLE_DIP_M = 0.066
#: Mixing circles: number of points and radius as a fraction of the rim radius.
#: The fraction leaves room for the tool's head: the model whisk's head is 0.027 m in radius, so in the
#: 0.085 m mixing bowl a tip circle of 0.6 x rim radius would touch the wall.
MIX_CIRCLE_POINTS = 8
MIX_RADIUS_FRACTION = 0.4
#: Height of the tool tip above a container's centre frame (its inner floor) while mixing (m).
MIX_HEIGHT_M = 0.026
#: A tool's axis stays within this angle of vertical while mixing (rad).
MIX_TOOL_TILT_RAD = math.radians(15.0)
#: Tools whose flat head reaches past their tip frame (the head's centre): (length beyond it along the tool's axis,
#: half the head's width), m, from tools/generate_models.py (the rubber spatula's 0.06 x 0.045 m blade, the turner's
#: 0.08 x 0.07 m one).  Worked upright in a bowl, such a tool's tip is held high enough that the head's end, the
#: tool tilted by up to TOOL_VERTICAL_LIMIT_RAD, stays HEAD_FLOOR_MARGIN_M above the floor: at MIX_HEIGHT_M the
#: rubber spatula's blade went through the mixing bowl's floor and no configuration reached the first key pose.
HEAD_BEYOND_TIP_M = {"rubber_spatula": (0.030, 0.0225), "turner": (0.040, 0.035)}
HEAD_FLOOR_MARGIN_M = 0.004
#: A tool stirring a pan (stir_fry) leans this far from vertical (rad), within STIR_LEAN_TOLERANCE_RAD: a turner
#: is worked leaning over, its blade's width level (within STIR_BLADE_ROLL_RAD).  Not upright: a vertical turner's
#: blade end reaches 0.04 m below its centre (the tip frame), through the pan's bottom, and from there the
#: collision-constrained IK rarely finds the lean (one such pose tried 29 s per seed and failed).
STIR_TOOL_TILT_RAD = math.radians(57.5)
STIR_LEAN_TOLERANCE_RAD = math.radians(7.5)
#: The stirring blade's width (the tip frame's y axis) stays within this angle of level (rad).
STIR_BLADE_ROLL_RAD = math.radians(10.0)
#: Height of the tool tip above a pan's centre frame while stirring (m): a turner's 0.08 x 0.07 m blade leaning by
#: 50 to 65 deg, its width within 10 deg of level, reaches at most 0.033 m below its centre (the tip frame), and
#: the model pan's centre frame is its inner floor, so its lowest corner stays about 2 mm off the pan.
STIR_HEIGHT_M = 0.035
#: The stirring blade's reach below its centre (the tip frame) is STIR_BLADE_HALF_LENGTH_M x cos(lean) plus
#: STIR_BLADE_OFFSET_M (its 0.07 m width rolled by STIR_BLADE_ROLL_RAD: 6 mm, half its thickness, 1 mm to spare
#: above the floor, the container's centre frame) (m): the model turner's 0.08 m blade.
STIR_BLADE_HALF_LENGTH_M = 0.04
STIR_BLADE_OFFSET_M = 0.0093
#: The stirring tool's shaft passes a container's rim this high above it (m): the model turner's 9 mm handle and the
#: planner's allowance.
STIR_SHAFT_ABOVE_RIM_M = 0.015
#: The least lean a deep container leaves a stirring tool (rad).
STIR_LEAN_MIN_RAD = math.radians(20.0)


def stir_lean_and_height(frames: "FrameQuery | None", container: str) -> tuple[float, float]:
    """(lean from vertical (rad), tip height above the centre frame (m)) of a tool stirring ``container``.

    STIR_TOOL_TILT_RAD and STIR_HEIGHT_M in a pan; in a deep container (a pot) the lean at which the shaft,
    leaning over the container's centre, still passes the rim (its radius away, STIR_SHAFT_ABOVE_RIM_M above it),
    and the tip raised so that the blade's end clears the bottom at the lean window's least angle."""
    depth = frames.vertical_distance(container, "centre", "rim") if frames is not None else None
    radius = rim_radius_m(frames, container)

    def height(lean: float) -> float:
        low = max(0.0, lean - STIR_LEAN_TOLERANCE_RAD)
        return max(STIR_HEIGHT_M, STIR_BLADE_HALF_LENGTH_M * math.cos(low) + STIR_BLADE_OFFSET_M)

    lean = STIR_TOOL_TILT_RAD
    if depth is None:
        return lean, STIR_HEIGHT_M
    while lean > STIR_LEAN_MIN_RAD and \
            height(lean) + radius / math.tan(lean + STIR_LEAN_TOLERANCE_RAD) < depth + STIR_SHAFT_ABOVE_RIM_M:
        lean -= math.radians(2.5)
    lean = max(lean, STIR_LEAN_MIN_RAD)
    return lean, height(lean)
#: A tool stirring a deep container (one whose depth leaves it less than STIR_TOOL_TILT_RAD of lean:
#: :func:`stir_lean_and_height`) turns on a circle of this fraction of the rim radius, not MIX_RADIUS_FRACTION: leaning
#: less, its shaft has less room at the rim.  Measured in the composed stew kitchen (tests/data/webstyle/dev
#: b10-pot-au-feu, the turner dissolving in the pot): at 0.4 two of the eight circle points had no collision-free IK
#: (59 s and 6 s of seeds); at 0.25 all eight solved, within 0.1 s each.
DEEP_STIR_RADIUS_FRACTION = 0.25


def mix_circle_radius_m(frames: "FrameQuery | None", container: str, stirring: bool) -> float:
    """Radius (m) of the circle a mixing tool's tip turns on in ``container``: MIX_RADIUS_FRACTION of the rim radius,
    DEEP_STIR_RADIUS_FRACTION when stirring a container too deep for the full lean."""
    fraction = MIX_RADIUS_FRACTION
    if stirring and stir_lean_and_height(frames, container)[0] < STIR_TOOL_TILT_RAD - 1e-9:
        fraction = DEEP_STIR_RADIUS_FRACTION
    return fraction * rim_radius_m(frames, container)


#: Rim radius used when a container has no spout frame to measure it from (m).
DEFAULT_RIM_RADIUS_M = 0.05
#: Waits when the recipe gives no duration (s).
DEFAULT_WAIT_S = {"bake": 60.0, "boil": 120.0, "simmer": 300.0, "parboil": 180.0, "steam": 300.0,
                  "rest": 60.0, "marinate": 600.0, "heat": 30.0, "heat_off": 0.0}
#: A lid's seat (its rim frame) is carried this high over a container's rim, and set down this high above it (m):
#: the lid's collision shapes start 4 mm above its seat, so it is let go 12 mm over the walls, outside the planner's
#: clearance bound (a set-down is not a task contact of clearance.py; the lid drops onto the rim when released).
LID_ABOVE_RIM_M = 0.06
LID_SEAT_M = 0.008
#: Operations whose seasonings are shaken out of their tilted containers (a seasoning task sprinkles them).
SHAKEN_OPERATIONS = frozenset({"sprinkle"}) | SEASONING_OPERATIONS
#: Sprinkling: to-and-fro moves of the tilted container over the target, and their amplitude (m).
SHAKE_COUNT = 4
SHAKE_AMPLITUDE_M = 0.015
#: Whisking (泡立てる) is mixing with this many more turns.
WHISK_EXTRA_TURNS = 2
#: A pressing tool (つぶす: vocab/planning/tool_work.tsv ``presses``) is raised this far above its working height
#: between presses (m): clear of the food it pressed, still inside the container's walls.
PRESS_RISE_M = 0.03
#: Number of clockwise turns of the mixing motion for a strong modifier (よく, しっかり...).
STRONG_MIX_WORDS = frozenset({"よく", "しっかり", "十分に", "丁寧に"})

ORIENTATIONS = ("frame", "keep", "upright", "tilt", "tip_down", "lean", "flat", "flipped", "tool_tilt", "free")


@dataclass(frozen=True)
class KeyPose:
    """A target pose for the gripper or a frame of the held object.

    ``reference``/``frame`` anchor it (object name, frame name);
    ``offset_m`` is added to that frame's origin in world axes (m);
    ``approach_m`` backs off along the reference frame's z axis (m);
    ``moving`` is the frame brought to the target: ``"tcp"`` or a frame of the
    held object (``"spout"``, ``"tip"``, ``"centre"``).
    ``orientation`` is one of :data:`ORIENTATIONS`:

    - ``frame``: TCP axes equal the reference frame's axes (grasping);
    - ``keep``: the TCP orientation of the previous key pose;
    - ``upright``: the held object's z axis within :data:`UPRIGHT_LIMIT_RAD` of vertical;
    - ``tilt``: the held container tilted by ``angle_rad`` towards its spout;
    - ``tip_down``: the held tool's axis (grasp -> tip) within ``angle_rad`` of straight down;
    - ``lean``: the held tool's axis at ``angle_rad`` from straight down (within :data:`STIR_LEAN_TOLERANCE_RAD`),
      its tip frame's y axis (a blade's width) within :data:`STIR_BLADE_ROLL_RAD` of level (stirring a pan);
    - ``flat``/``flipped``: the held tool's tip-frame z axis up / down (turner blade);
    - ``tool_tilt``: the held tool's tip-frame z axis at ``angle_rad`` from vertical (ladle pouring);
    - ``free``: no orientation constraint.

    ``fine`` marks a short motion from the previous key pose (approach, circle,
    lift) planned as a straight joint-space step rather than free transit.
    """

    label: str
    reference: str
    frame: str
    offset_m: tuple[float, float, float] = (0.0, 0.0, 0.0)
    approach_m: float = 0.0
    moving: str = "tcp"
    orientation: str = "frame"
    angle_rad: float = 0.0
    fine: bool = False
    position_tolerance_m: float = 0.004

    def __post_init__(self):
        if self.orientation not in ORIENTATIONS:
            raise ValueError(f"unknown orientation {self.orientation!r}")


FOOD_ACTIONS = ("appear", "load", "land")


@dataclass(frozen=True)
class FoodEvent:
    """A change of a food body (planning/food.py), between motion primitives: it ``appear``s on ``surface``
    (a batter poured there becomes a body of ``model``), the held tool's blade under it ``load``s it (carries it
    from now on), or it is let go and ``land``s on ``surface``."""

    action: str
    food: str
    surface: str | None = None
    model: str | None = None

    def __post_init__(self):
        if self.action not in FOOD_ACTIONS:
            raise ValueError(f"unknown food action {self.action!r}")


@dataclass(frozen=True)
class Primitive:
    """One primitive motion of the library.

    ``name`` is one of grab, release, move, pour, add, mix, flip, wait, change.
    ``key_poses`` are visited in order (motion primitives); ``held`` is the
    object welded to the gripper during it; ``grip`` is ``"close"``/``"open"``
    for grab/release, with ``grasp_object`` the object taken or put down;
    ``wait_s`` the pause (s); ``change`` the instrument command
    (``"hot_plate=low"``); ``keep_upright`` says the held object carries
    food and must stay upright (within ``upright_limit_rad``; for a tool its
    tip frame's z axis) along the whole motion.  ``food_event`` makes the primitive (named ``food``) a change of a
    food body, not a motion; ``under_food`` names the resting food body the held tool's blade slides in under
    during a motion (that pair is a task contact left out of the checks: clearance.py, docs/clearance.md).
    """

    name: str
    key_poses: tuple[KeyPose, ...] = ()
    held: str | None = None
    grip: str | None = None
    grasp_object: str | None = None
    wait_s: float = 0.0
    change: str | None = None
    keep_upright: bool = False
    upright_limit_rad: float = UPRIGHT_LIMIT_RAD
    food_event: FoodEvent | None = None
    under_food: str | None = None


@dataclass(frozen=True)
class TaskMotion:
    """The primitives of one task, with its place in the recipe."""

    step: int
    task: int
    operation: str
    primitives: tuple[Primitive, ...]


def skipped_task(resolved: ResolvedTask) -> SkippedTask:
    return SkippedTask(resolved.step, resolved.index, resolved.operation, resolved.reason)


# --------------------------------------------------------------------------
# Building blocks


def _pick(name: str) -> tuple[Primitive, ...]:
    """Approach ``name``'s grasp frame from its approach side and close the gripper."""
    return (
        Primitive("move", (KeyPose(f"above {name}", name, "grasp", approach_m=APPROACH_M),)),
        Primitive("approach", (KeyPose(f"at {name} grasp", name, "grasp", fine=True),)),  # a task contact
        Primitive("grab", grip="close", grasp_object=name, held=name),
    )


def _lift(name: str, upright: bool) -> Primitive:
    """Lift the object just grasped off its place (a task contact with what it stood on and beside)."""
    height = LIFT_M if upright else TOOL_LIFT_M
    return Primitive("lift", (KeyPose(f"lift {name}", name, "grasp", offset_m=(0.0, 0.0, height),
                                      orientation="upright" if upright else "keep", fine=True),),
                     held=name, keep_upright=upright)


def _put_back(name: str) -> tuple[Primitive, ...]:
    """Carry ``name`` back above its place (in its original orientation), lower it, open, back off."""
    return (
        Primitive("move", (KeyPose(f"above {name} place", name, "grasp", offset_m=(0.0, 0.0, LIFT_M)),), held=name),
        Primitive("place", (KeyPose(f"{name} place", name, "grasp", fine=True),), held=name),  # a task contact
        Primitive("release", grip="open", grasp_object=name),
        Primitive("leave", (KeyPose(f"leave {name}", name, "grasp", approach_m=APPROACH_M, fine=True),)),
    )


def rim_radius_m(frames: "FrameQuery", container: str) -> float:
    """The container's rim radius (m): rim -> spout distance when it has a spout, else the default."""
    if frames is not None:
        radius = frames.horizontal_distance(container, "rim", "spout")
        if radius is not None and radius > 0.01:
            return radius
    return DEFAULT_RIM_RADIUS_M


def spout_above_rim_m(frames: "FrameQuery | None", container: str) -> float:
    """How high (m) a held container's spout is carried over a target's rim: ABOVE_RIM_M, or higher for a deep
    container, so that its bottom (centre frame, BOTTOM_ABOVE_RIM_M) clears the rim too."""
    depth = frames.vertical_distance(container, "centre", "spout") if frames is not None else None
    return ABOVE_RIM_M if depth is None else max(ABOVE_RIM_M, depth + BOTTOM_ABOVE_RIM_M)


class FrameQuery:  # pragma: no cover - protocol
    """What the library may ask about frames (answered by the planner from the scene)."""

    def horizontal_distance(self, obj: str, frame_a: str, frame_b: str) -> float | None: ...

    def vertical_distance(self, obj: str, frame_a: str, frame_b: str) -> float | None:
        """How far (m) ``frame_b`` of ``obj`` is above ``frame_a``, None when either is missing."""
        return None

    def has_frame(self, obj: str, frame: str) -> bool: ...

    def height(self, obj: str, frame: str) -> float | None:
        """How high (m) ``frame`` of ``obj`` is above the world origin where it stands, None when it has none."""
        return None

    def model_name(self, obj: str) -> str | None:
        """The model stem of ``obj`` (``hot_plate``), None when unknown."""
        return None

    def food_on(self, surface: str) -> str | None:
        """The food body resting on ``surface``, None when there is none (food tracked as contents only)."""
        return None


# --------------------------------------------------------------------------
# Operations


def _add_motion(resolved: ResolvedTask, frames: FrameQuery | None) -> list[Primitive]:
    """add/pour/sprinkle without a tool: each source container is picked, poured over the target, put back."""
    primitives: list[Primitive] = []
    target = resolved.target
    pour_name = "pour" if resolved.operation == "pour" else "add"
    for source in resolved.sources:
        # over its spout, or (a plate: no spout) slid off tilted with its rim centre over the target (emptying.tsv)
        way = emptying_way(frames.model_name(source)) if frames is not None else None
        primitives.extend(poured_over(source, target, frames, pour_name, way,
                                      shaken=resolved.operation in SHAKEN_OPERATIONS))
    primitives.extend(_food_appears(resolved, frames))
    return primitives


def poured_over(source: str, target: str, frames: FrameQuery | None, name: str, way: str | None = None,
                shaken: bool = False, bodies_ride: bool = True) -> list[Primitive]:
    """``source`` picked, carried upright over ``target``, tilted (POUR_TILT_RAD over its spout, or slid off at
    SLIDE_TILT_RAD when ``way`` is ``slide``), shaken when ``shaken``, righted, carried back and put back; a food
    body riding in the source lands on the target when ``bodies_ride``.  The pour of add/pour/sprinkle and drain."""
    primitives: list[Primitive] = list(_pick(source))
    primitives.append(_lift(source, upright=True))
    lip, tilted, angle = pouring_frame(way), 0.05, POUR_TILT_RAD
    above = spout_above_rim_m(frames, source)
    if way == "slide":
        tilted = above = slide_height_m(frames, source)
        angle = SLIDE_TILT_RAD
    primitives.append(Primitive("move", _carry_keys(source, target, frames, above) + (
        KeyPose(f"{source} {lip} above {target}", target, "rim", offset_m=(0.0, 0.0, above),
                moving=lip, orientation="upright"),
    ), held=source, keep_upright=True))
    tilt = KeyPose(f"tilt {source} over {target}", target, "rim", offset_m=(0.0, 0.0, tilted), moving=lip,
                   orientation="tilt", angle_rad=angle, fine=True, position_tolerance_m=0.02)
    shakes = _shakes(source, target, tilt) if shaken else ()
    riding = frames.food_on(source) if frames is not None and bodies_ride else None  # a body slides out
    primitives.append(Primitive(name, (tilt,) + shakes + (
        KeyPose(f"right {source}", target, "rim", offset_m=(0.0, 0.0, above), moving=lip,
                orientation="upright", fine=True, position_tolerance_m=0.02),
    ), held=source))
    if riding is not None:  # it rode in the source through the tilt and lands on the target
        primitives.append(Primitive("food", held=source, food_event=FoodEvent("land", riding, surface=target)))
    back = _return_keys(source, target, frames, above)
    if back:  # back the way it came: level at the carry height, not diagonally through the pot's wall
        primitives.append(Primitive("move", back, held=source))
    primitives.extend(_put_back(source))
    return primitives


#: A held container's carry goes through level waypoints when its spout's height after the lift and over the
#: target differ by more than this (m): the straight joint line of a diagonal carry (a bowl rising onto a tall pot,
#: a pan lowered onto the plate beside the bowls) passes through the target's wall or the bowls on the way, and an
#: upright path around them is a constrained search (E602/E607 in devset/01-nikujaga, 10-chinjao-rosu).
CARRY_LEVEL_STEP_M = 0.03


#: A full ladle goes across level, then down, when the rim it came out of is this much higher than the target's
#: centre (m): out of the pot onto the plate 0.12 m (E607 'ladle over plate' at load 10 in devset/01-nikujaga's
#: kitchen, the bowls between them); the mixing bowl onto the hot plate (0.04 m, the README's pancake) plans
#: directly.
LADLE_LEVEL_STEP_M = 0.06


def _carry_keys(source: str, target: str, frames: FrameQuery | None, above: float) -> tuple[KeyPose, ...]:
    """Waypoints of a held container's carry to its pour over ``target`` (spout ``above`` the target's rim): up to
    the carry height above its own place first when the pour is higher than the lift (onto a tall pot), over the
    target at the carry height then down when it is lower (a pan onto the plate); none when they are level
    (within CARRY_LEVEL_STEP_M) or the heights are unknown.  The carry height is the higher of the two."""
    lifted = frames.height(source, "spout") if frames is not None else None
    rim = frames.height(target, "rim") if frames is not None else None
    if lifted is None or rim is None:
        return ()
    lifted += LIFT_M
    pour = rim + above
    carry = max(lifted, pour)
    keys = []
    if carry - lifted > CARRY_LEVEL_STEP_M:
        keys.append(KeyPose(f"{source} raised to its carry height", source, "spout",
                            offset_m=(0.0, 0.0, carry - lifted + LIFT_M), moving="spout", orientation="upright",
                            fine=True))
    if carry - pour > CARRY_LEVEL_STEP_M:
        keys.append(KeyPose(f"{source} carried level over {target}", target, "rim", offset_m=(0.0, 0.0, carry - rim),
                            moving="spout", orientation="upright"))
    return tuple(keys)


def _return_keys(source: str, target: str, frames: FrameQuery | None, above: float) -> tuple[KeyPose, ...]:
    """Waypoints of an emptied container's way back from its pour over ``target`` to above its place, the carry of
    :func:`_carry_keys` reversed: up over the target to the carry height when it came down to pour, or across
    level to above its place when it went up (then :func:`_put_back` goes down); none for a level carry."""
    keys = _carry_keys(source, target, frames, above)
    back = []
    for key in reversed(keys):
        if key.reference == target:  # it came down over the target: up there first
            back.append(KeyPose(f"{source} up over {target}", target, key.frame, offset_m=key.offset_m,
                                moving=key.moving, orientation="upright", fine=True))
        else:  # it went up above its place: across at that height
            back.append(KeyPose(f"{source} back level above its place", source, key.frame, offset_m=key.offset_m,
                                moving=key.moving, orientation="upright"))
    return tuple(back)


def food_model_for(operation: str, surface_model: str | None, foods: tuple[str, ...]) -> str | None:
    """The food model that ``operation`` of ``foods`` onto a surface of model ``surface_model`` makes (a batter of
    ホットケーキミックス poured onto the hot plate: ``pancake``; vocab/planning/food_bodies.tsv, whose ``batter``
    endings one of the foods must end in), or None: the food stays contents (a sauce poured into a pan)."""
    if surface_model is None:
        return None
    for row in planning_table("food_bodies.tsv"):
        if row["operation"] == operation and row["surface"] == surface_model:
            endings = tuple(row["batter"].split("|"))
            if any(food.endswith(endings) for food in foods):
                return row["model"]
    return None


def _food_appears(resolved: ResolvedTask, frames: FrameQuery | None) -> list[Primitive]:
    """A batter poured on a flat cooking surface becomes a food body there (vocab/planning/food_bodies.tsv)."""
    if frames is None or resolved.target is None:
        return []
    model = food_model_for(resolved.operation, frames.model_name(resolved.target), resolved.foods)
    if model is None:
        return []
    name = f"{model}_{resolved.step}_{resolved.index + 1}"
    return [Primitive("food", food_event=FoodEvent("appear", name, surface=resolved.target, model=model))]


def _shakes(source: str, target: str, tilt: KeyPose) -> tuple[KeyPose, ...]:
    """Sprinkling: the container, tilted as at ``tilt``, moved to and fro over the target, SHAKE_COUNT times."""
    keys = []
    for k in range(SHAKE_COUNT):
        dx = SHAKE_AMPLITUDE_M if k % 2 == 0 else -SHAKE_AMPLITUDE_M
        keys.append(replace(tilt, label=f"shake {source} over {target} {k + 1}",
                            offset_m=(tilt.offset_m[0] + dx, tilt.offset_m[1], tilt.offset_m[2])))
    return tuple(keys)


def _mix_motion(resolved: ResolvedTask, frames: FrameQuery | None, work: ToolWork | None = None) -> list[Primitive]:
    """Grab the tool, tip down inside the rim, clockwise circles (or, for a tool_work.tsv ``presses`` operation,
    the tip lowered and raised at points of the circle; for ``strokes``, drawn from the centre outwards), lift,
    put the tool back."""
    tool, container = resolved.tool, resolved.target
    strong = any(m in STRONG_MIX_WORDS for m in resolved.modifiers)
    turns = 2 if strong else 1
    if resolved.operation == "whisk":
        turns += WHISK_EXTRA_TURNS
    work = work if work is not None else tool_work(resolved.operation)
    if work is not None and work.work == "circles":  # 練る: the mixing circles, longer
        turns = work.count + (1 if strong else 0)
    depth_frame = "centre"
    # cookware on a heater is stirred with the tool leaning (a turner's blade is worked at a slant), whether the
    # recipe says 炒める or 混ぜる there; a bowl off the heat is mixed with the tool upright
    stirring = resolved.operation == "stir_fry" or resolved.heater is not None
    orientation = "lean" if stirring else "tip_down"
    radius = mix_circle_radius_m(frames, container, stirring)
    stir_lean, stir_height = stir_lean_and_height(frames, container)
    into_tilt, circle_tilt = (stir_lean, stir_lean) if stirring \
        else (MIX_TOOL_TILT_RAD, TOOL_VERTICAL_LIMIT_RAD)
    primitives = list(_pick(tool))
    primitives.append(_lift(tool, upright=False))
    primitives.append(Primitive("move", (
        KeyPose(f"{tool} tip above {container}", container, "rim", offset_m=(0.0, 0.0, TIP_ABOVE_RIM_M), moving="tip",
                orientation=orientation, angle_rad=into_tilt if stirring else TOOL_VERTICAL_LIMIT_RAD),
    ), held=tool))
    height = stir_height if stirring else upright_work_height_m(frames, tool)
    pressing = work is not None and work.work == "presses"
    entry_height = height + PRESS_RISE_M if pressing else height  # a press starts over the food
    circle = [KeyPose(f"{tool} tip into {container}", container, depth_frame, offset_m=(0.0, 0.0, entry_height),
                      moving="tip", orientation=orientation, angle_rad=into_tilt, fine=True)]
    if pressing:
        circle.extend(_press_keys(tool, container, depth_frame, radius, height, work.count, orientation, circle_tilt))
    elif work is not None and work.work == "strokes":
        circle.extend(_stroke_keys(container, depth_frame, radius, height, work.count, orientation, circle_tilt))
    else:
        for turn in range(turns):
            for k in range(MIX_CIRCLE_POINTS + 1):
                angle = -2.0 * math.pi * k / MIX_CIRCLE_POINTS  # clockwise seen from above
                circle.append(KeyPose(f"mix {container} turn {turn + 1} point {k}", container, depth_frame,
                                      offset_m=(radius * math.cos(angle), radius * math.sin(angle), height),
                                      moving="tip", orientation=orientation, angle_rad=circle_tilt,
                                      fine=True, position_tolerance_m=0.006))
    circle.append(KeyPose(f"{tool} tip out of {container}", container, "rim", offset_m=(0.0, 0.0, TIP_ABOVE_RIM_M),
                          moving="tip", orientation=orientation, angle_rad=into_tilt, fine=True))
    primitives.append(Primitive("mix", tuple(circle), held=tool))
    primitives.extend(_put_back(tool))
    return primitives


def upright_work_height_m(frames: "FrameQuery | None", tool: str | None) -> float:
    """Height (m) of a tool's tip above a container's centre frame (its inner floor) when it works upright:
    MIX_HEIGHT_M, or higher for a tool whose head reaches past its tip (HEAD_BEYOND_TIP_M)."""
    model = frames.model_name(tool) if frames is not None and tool is not None else None
    if model not in HEAD_BEYOND_TIP_M:
        return MIX_HEIGHT_M
    beyond, half_width = HEAD_BEYOND_TIP_M[model]
    return max(MIX_HEIGHT_M, beyond + half_width * math.sin(TOOL_VERTICAL_LIMIT_RAD) + HEAD_FLOOR_MARGIN_M)


def _press_keys(tool: str, container: str, frame: str, radius: float, height: float, count: int,
                orientation: str, tilt: float) -> list[KeyPose]:
    """The tip pressed down to ``height`` above ``container``'s ``frame`` and raised PRESS_RISE_M again at ``count``
    points: the centre, then points spaced round the mixing circle of ``radius`` (m)."""
    keys: list[KeyPose] = []
    for k in range(count):
        angle = -2.0 * math.pi * (k - 1) / max(count - 1, 1)
        x, y = (0.0, 0.0) if k == 0 else (radius * math.cos(angle), radius * math.sin(angle))
        for depth, what in ((PRESS_RISE_M, "over"), (0.0, "press"), (PRESS_RISE_M, "off")):
            keys.append(KeyPose(f"{what} {container} point {k + 1}", container, frame,
                                offset_m=(x, y, height + depth), moving="tip", orientation=orientation,
                                angle_rad=tilt, fine=True, position_tolerance_m=0.006))
    return keys


def _stroke_keys(container: str, frame: str, radius: float, height: float, count: int, orientation: str,
                 tilt: float, tolerance_m: float = 0.006) -> list[KeyPose]:
    """The tip drawn at ``height`` above ``container``'s ``frame`` from the centre out to a point of the mixing
    circle of ``radius`` (m), raised PRESS_RISE_M, carried back over the centre and lowered, ``count`` times round
    (each key pose within ``tolerance_m``)."""
    keys: list[KeyPose] = []
    for k in range(count):
        angle = -2.0 * math.pi * k / count
        x, y = radius * math.cos(angle), radius * math.sin(angle)
        for (px, py, dz), what in (((x, y, 0.0), "out"), ((x, y, PRESS_RISE_M), "lift"),
                                   ((0.0, 0.0, PRESS_RISE_M), "back"), ((0.0, 0.0, 0.0), "down")):
            keys.append(KeyPose(f"stroke {container} {k + 1} {what}", container, frame, offset_m=(px, py, height + dz),
                                moving="tip", orientation=orientation, angle_rad=tilt, fine=True,
                                position_tolerance_m=tolerance_m))
    return keys


def _ladle_motion(resolved: ResolvedTask, frames: FrameQuery | None) -> list[Primitive]:
    """Grab the ladle, dip it in the source, carry it upright over the target, tilt, put it back."""
    tool, target = resolved.tool, resolved.target
    primitives = list(_pick(tool))
    primitives.append(_lift(tool, upright=False))
    for source in resolved.sources:
        dip = KeyPose(f"{tool} dip in {source}", source, "centre", offset_m=(0.0, 0.0, LADLE_DIP_M), moving="tip",
                      orientation="flat", angle_rad=LADLE_HANDLE_ELEVATION_RAD, fine=True,
                      position_tolerance_m=_dip_tolerance_m(frames, source))
        primitives.extend(_ladled_over(tool, source, dip, target, frames))
    primitives.extend(_put_back(tool))
    primitives.extend(_food_appears(resolved, frames))
    return primitives


def _ladled_over(tool: str, source: str, dip: KeyPose, target: str, frames: FrameQuery | None) -> list[Primitive]:
    """The held ladle into ``source`` to ``dip``, out, carried with its cup level over ``target`` (across at the
    height it came out at first, out of a tall pot), tilted there and righted."""
    primitives = [Primitive("scoop", (  # into the pot, dip, out: a task contact of the ladle and the pot
        KeyPose(f"{tool} above {source}", source, "rim", offset_m=(0.0, 0.0, ABOVE_RIM_M), moving="tip",
                orientation="flat", angle_rad=LADLE_HANDLE_ELEVATION_RAD),
        dip,
        KeyPose(f"{tool} out of {source}", source, "rim", offset_m=(0.0, 0.0, ABOVE_RIM_M), moving="tip",
                orientation="flat", angle_rad=LADLE_CARRY_TILT_RAD, fine=True),
    ), held=tool)]
    out_of = frames.height(source, "rim") if frames is not None else None
    over = frames.height(target, "centre") if frames is not None else None
    level = ()
    if out_of is not None and over is not None and out_of - over > LADLE_LEVEL_STEP_M:
        # out of a tall pot: across at the height it came out at, then down (not diagonally past the bowls)
        level = (KeyPose(f"{tool} carried level over {target}", target, "centre",
                         offset_m=(0.0, 0.0, out_of - over + ABOVE_RIM_M), moving="tip", orientation="flat",
                         angle_rad=LADLE_CARRY_TILT_RAD),)
    primitives.append(Primitive("move", level + (  # full: the cup level as a held container is upright
        KeyPose(f"{tool} over {target}", target, "centre", offset_m=(0.0, 0.0, ABOVE_RIM_M), moving="tip",
                orientation="flat", angle_rad=LADLE_CARRY_TILT_RAD),
    ), held=tool, keep_upright=True, upright_limit_rad=UPRIGHT_LIMIT_RAD))
    primitives.append(Primitive("pour", (
        KeyPose(f"tilt {tool} over {target}", target, "centre", offset_m=(0.0, 0.0, ABOVE_RIM_M), moving="tip",
                orientation="tool_tilt", angle_rad=math.radians(80.0), fine=True, position_tolerance_m=0.02),
        KeyPose(f"right {tool}", target, "centre", offset_m=(0.0, 0.0, ABOVE_RIM_M), moving="tip",
                orientation="flat", angle_rad=LADLE_HANDLE_ELEVATION_RAD, fine=True, position_tolerance_m=0.02),
    ), held=tool))
    return primitives


#: A skimming ladle's cup (its tip frame) dips this far below the rim of the container it skims (m): at the
#: surface of a pot filled to about three quarters (the model pot is 0.094 m deep inside: 25 mm under its rim is
#: 69 mm above its floor, about where the scooping dip LADLE_DIP_M goes, so the same reach and tolerance serve).
SKIM_BELOW_RIM_M = 0.025


def skim_dip_height_m(frames: FrameQuery | None, container: str) -> float:
    """Height (m) of a skimming ladle's tip above ``container``'s centre frame (its inner floor): SKIM_BELOW_RIM_M
    under the rim, never below the scooping dip LADLE_DIP_M; LADLE_DIP_M when the depth is unknown."""
    depth = frames.vertical_distance(container, "centre", "rim") if frames is not None else None
    return LADLE_DIP_M if depth is None else max(LADLE_DIP_M, depth - SKIM_BELOW_RIM_M)


def _skim_motion(resolved: ResolvedTask, frames: FrameQuery | None) -> list[Primitive]:
    """アクを取る: grab the ladle, dip its cup at the surface of the container's liquid, carry it level over the
    discard bowl, empty it there, put the ladle back (planning/skimming.py)."""
    tool, container, discard = resolved.tool, resolved.target, getattr(resolved, "discard", None)
    if discard is None:
        raise ValueError(f"step {resolved.step}: skim has no bowl to empty the scum into")
    primitives = list(_pick(tool))
    primitives.append(_lift(tool, upright=False))
    dip = KeyPose(f"{tool} skims the surface in {container}", container, "centre",
                  offset_m=(0.0, 0.0, skim_dip_height_m(frames, container)), moving="tip", orientation="flat",
                  angle_rad=LADLE_HANDLE_ELEVATION_RAD, fine=True,
                  position_tolerance_m=_dip_tolerance_m(frames, container))
    primitives.extend(_ladled_over(tool, container, dip, discard, frames))
    primitives.extend(_put_back(tool))
    return primitives


#: Position tolerance of a ladle's dip in a container deeper than LADLE_DIP_M (its rim above the dipping cup: the
#: pot), where the handle passes close over the rim (m).  Measured in tests/data/webstyle/dev/b10-pot-au-feu's
#: composed kitchen at load 12: at the default 4 mm no configuration reaches the dip (the solver's nearest put the
#: tip 7 mm higher, the clearance and the cup's level at their bounds: E601, also in shared puripuri-6); at 15 mm it
#: solves in 16 s, the cup still wholly below the rim.
LADLE_DEEP_DIP_TOLERANCE_M = 0.015


def _dip_tolerance_m(frames: FrameQuery | None, source: str) -> float:
    """The ladle dip's position tolerance in ``source`` (m): LADLE_DEEP_DIP_TOLERANCE_M in a container deeper than
    the dip (the pot), else KeyPose's default (the mixing bowl: the pancake's batter)."""
    depth = frames.vertical_distance(source, "centre", "rim") if frames is not None else None
    deep = depth is not None and depth > LADLE_DIP_M
    return LADLE_DEEP_DIP_TOLERANCE_M if deep else KeyPose.__dataclass_fields__["position_tolerance_m"].default


def _turner_under(tool: str, surface: str) -> tuple[KeyPose, ...]:
    """Over food tracked as contents only (no body): above the surface, near it, lifted."""
    return (
        KeyPose(f"{tool} above food on {surface}", surface, "centre", offset_m=(0.0, 0.0, 0.06), moving="tip",
                orientation="flat", angle_rad=math.radians(20.0)),
        KeyPose(f"{tool} under food on {surface}", surface, "centre", offset_m=(0.0, 0.0, TURNER_UNDER_M), moving="tip",
                orientation="flat", angle_rad=math.radians(20.0), fine=True, position_tolerance_m=0.006),
        KeyPose(f"{tool} lifts food", surface, "centre", offset_m=(0.0, 0.0, 0.07), moving="tip",
                orientation="flat", angle_rad=math.radians(20.0), fine=True),
    )


def _turner_under_body(tool: str, food: str, surface: str, kind: str) -> list[Primitive]:
    """The turner's blade slides in between food body ``food`` and ``surface`` (from the food's edge on the robot's
    side to under its centre, the blade's underside a few mm above the surface), takes it on, lifts it."""
    return [
        Primitive("move", (KeyPose(f"{tool} above the edge of {food}", food, "edge", offset_m=(0.0, 0.0, 0.05),
                                   moving="tip", orientation="flat", angle_rad=math.radians(20.0)),), held=tool),
        Primitive(kind, (
            KeyPose(f"{tool} at the edge of {food}", food, "edge", offset_m=(0.0, 0.0, TURNER_SLIDE_M), moving="tip",
                    orientation="flat", angle_rad=TURNER_SLIDE_TILT_RAD, fine=True, position_tolerance_m=TURNER_SLIDE_TOLERANCE_M),
            KeyPose(f"{tool} under {food}", food, "centre", offset_m=(0.0, 0.0, TURNER_SLIDE_M), moving="tip",
                    orientation="flat", angle_rad=TURNER_SLIDE_TILT_RAD, fine=True, position_tolerance_m=TURNER_SLIDE_TOLERANCE_M),
        ), held=tool, under_food=food),
        Primitive("food", held=tool, food_event=FoodEvent("load", food)),
        Primitive(kind, (KeyPose(f"{tool} lifts {food}", surface, "centre", offset_m=(0.0, 0.0, TURNER_LIFT_M),
                                 moving="tip", orientation="flat", angle_rad=math.radians(20.0), fine=True),),
                  held=tool),
    ]


def _flip_motion(resolved: ResolvedTask, frames: FrameQuery | None) -> list[Primitive]:
    """Grab the turner, slide under the food, turn the blade over (past vertical), put it back.

    With a food body on the surface (a pancake: planning/food.py) the blade goes in under it, carries it through
    the turn and lets it fall onto its other face where it lay; with food tracked as contents only the blade turns
    over above the surface."""
    tool, surface = resolved.tool, resolved.target
    food = frames.food_on(surface) if frames is not None else None
    primitives = list(_pick(tool))
    primitives.append(_lift(tool, upright=False))
    turn_over = KeyPose(f"{tool} turns over", surface, "centre", offset_m=(0.0, 0.0, FLIP_HEIGHT_M), moving="tip",
                        orientation="flipped", angle_rad=FLIP_FROM_DOWN_RAD, position_tolerance_m=0.03)
    turn_back = KeyPose(f"{tool} turns back", surface, "centre", offset_m=(0.0, 0.0, FLIP_HEIGHT_M), moving="tip",
                        orientation="flat", angle_rad=math.radians(20.0), position_tolerance_m=0.02)
    if food is None:
        primitives.append(Primitive("move", _turner_under(tool, surface)[:1], held=tool))
        primitives.append(Primitive("flip", _turner_under(tool, surface)[1:] + (turn_over, turn_back), held=tool))
    else:
        primitives.extend(_turner_under_body(tool, food, surface, "flip"))
        primitives.append(Primitive("flip", (turn_over,), held=tool))
        primitives.append(Primitive("food", held=tool, food_event=FoodEvent("land", food, surface=surface)))
        primitives.append(Primitive("flip", (turn_back,), held=tool))
    primitives.extend(_put_back(tool))
    return primitives


def _transfer_motion(resolved: ResolvedTask, frames: FrameQuery | None) -> list[Primitive]:
    """With a turner: under the food, over the destination, tilt; without: pick the container and pour.

    A food body on the source (a pancake) rides on the blade and slides off onto the destination's centre."""
    if resolved.tool is None:
        return _add_motion(resolved, frames)
    tool, destination = resolved.tool, resolved.target
    source = resolved.sources[0]
    food = frames.food_on(source) if frames is not None else None
    primitives = list(_pick(tool))
    primitives.append(_lift(tool, upright=False))
    if food is None:
        primitives.append(Primitive("move", _turner_under(tool, source)[:1], held=tool))
        primitives.append(Primitive("scoop", _turner_under(tool, source)[1:], held=tool))  # under the food: a contact
    else:
        primitives.extend(_turner_under_body(tool, food, source, "scoop"))
    primitives.append(Primitive("move", (
        KeyPose(f"{tool} over {destination}", destination, "centre", offset_m=(0.0, 0.0, TRANSFER_HEIGHT_M),
                moving="tip", orientation="flat", angle_rad=math.radians(20.0)),
    ), held=tool))
    primitives.append(Primitive("pour", (
        KeyPose(f"{tool} tilts over {destination}", destination, "centre", offset_m=(0.0, 0.0, TRANSFER_HEIGHT_M),
                moving="tip",
                orientation="tool_tilt", angle_rad=math.radians(60.0), fine=True, position_tolerance_m=0.02),
    ), held=tool))
    if food is not None:
        primitives.append(Primitive("food", held=tool, food_event=FoodEvent("land", food, surface=destination)))
    primitives.extend(_put_back(tool))
    return primitives


def _lid_on_motion(lid: str, container: str) -> list[Primitive]:
    """Pick the lid, carry it level over the container, lower its seat onto the rim, let go, back off."""
    primitives = [*_pick(lid), _lift(lid, upright=True)]
    primitives.append(Primitive("move", (
        KeyPose(f"{lid} above {container}", container, "rim", offset_m=(0.0, 0.0, LID_ABOVE_RIM_M), moving="rim",
                orientation="upright"),
    ), held=lid))
    primitives.append(Primitive("cover", (
        KeyPose(f"{lid} on {container}", container, "rim", offset_m=(0.0, 0.0, LID_SEAT_M), moving="rim",
                orientation="upright", fine=True, position_tolerance_m=0.003),
    ), held=lid))
    primitives.append(Primitive("release", grip="open", grasp_object=lid))
    primitives.append(Primitive("leave", (KeyPose(f"leave {lid}", lid, "grasp", approach_m=APPROACH_M, fine=True),)))
    return primitives


def _lid_off_motion(lid: str, container: str) -> list[Primitive]:
    """Pick the lid where it rests on the container, lift it straight up, put it back in its place."""
    primitives = list(_pick(lid))
    primitives.append(Primitive("cover", (
        KeyPose(f"lift {lid} off {container}", container, "rim", offset_m=(0.0, 0.0, LID_ABOVE_RIM_M), moving="rim",
                orientation="upright", fine=True, position_tolerance_m=0.01),
    ), held=lid))
    primitives.extend(_put_back(lid))
    return primitives


def _heater_motion(resolved: ResolvedTask) -> list[Primitive]:
    primitives = []
    if resolved.heat is not None and resolved.heater is not None:
        primitives.append(Primitive("change", change=f"{resolved.heater}={resolved.heat}"))
    wait = resolved.duration_s if resolved.duration_s is not None else DEFAULT_WAIT_S.get(resolved.operation, 60.0)
    if wait > 0.0:
        primitives.append(Primitive("wait", wait_s=wait))
    return primitives


#: Tool models whose head is a cup that carries food (scooped from a source, carried level, poured).
SCOOPING_MODELS = frozenset({"ladle"})


def _scoops(tool: str | None, frames: FrameQuery | None) -> bool:
    """Whether ``tool`` is a scooping tool (:data:`SCOOPING_MODELS`, with a tip frame at its cup)."""
    return tool is not None and frames is not None and frames.model_name(tool) in SCOOPING_MODELS \
        and frames.has_frame(tool, "tip")


def task_motion(resolved: ResolvedTask, frames: FrameQuery | None = None) -> TaskMotion:
    """The primitives of one executable task (raises ValueError for a task that is not executable)."""
    if not resolved.executable:
        raise ValueError(f"step {resolved.step}: {resolved.operation} is not executable: {resolved.reason}")
    from kitchen_planner.planning.appliances import LoadedTask, loading_motion
    from kitchen_planner.planning.within import STROKE_COUNT, WithinTask
    from kitchen_planner.planning.folding import FoldTask
    from kitchen_planner.planning.lifting import is_lifted
    from kitchen_planner.planning.wiping import WipeTask, wipe_motion

    if isinstance(resolved, LoadedTask):  # into an appliance, run it, out (planning/appliances.py)
        return TaskMotion(resolved.step, resolved.index, resolved.operation, tuple(loading_motion(resolved, frames)))
    if isinstance(resolved, WipeTask):  # the paper drawn over the container's floor (planning/wiping.py)
        return TaskMotion(resolved.step, resolved.index, resolved.operation, tuple(wipe_motion(resolved, frames)))
    if isinstance(resolved, FoldTask):  # rolled over where it cooks (planning/folding.py): the flip motion
        return TaskMotion(resolved.step, resolved.index, resolved.operation, tuple(_flip_motion(resolved, frames)))
    if isinstance(resolved, WithinTask):  # the food worked where it is (planning/within.py): strokes of the tool
        work = ToolWork(resolved.operation, "strokes", STROKE_COUNT)
        return TaskMotion(resolved.step, resolved.index, resolved.operation, tuple(_mix_motion(resolved, frames, work)))
    op = {"serve": "transfer", "dissolve": "mix"}.get(resolved.operation, resolved.operation)
    lid_off, lid_on = lid_moves(resolved)
    primitives: list[Primitive] = []
    for lid, container in lid_off:  # a covered container is opened before the task works in it
        primitives.extend(_lid_off_motion(lid, container))
    if op in COVER_OPERATIONS:
        if not lid_off and not lid_on:
            raise ValueError(f"step {resolved.step}: {op} moves no lid")
    elif op in MOVING_OPERATIONS or op in SEASONING_OPERATIONS:
        if resolved.heat is not None and resolved.heater is not None:
            primitives.append(Primitive("change", change=f"{resolved.heater}={resolved.heat}"))
        if is_lifted(resolved):  # off a flat plate with the turner's blade (planning/lifting.py)
            primitives.extend(_transfer_motion(resolved, frames))
        elif resolved.tool is not None and frames is not None and frames.has_frame(resolved.tool, "tip"):
            primitives.extend(_ladle_motion(resolved, frames))
        else:
            primitives.extend(_add_motion(resolved, frames))
    elif op in MIXING_OPERATIONS:
        if resolved.heat is not None and resolved.heater is not None:
            primitives.append(Primitive("change", change=f"{resolved.heater}={resolved.heat}"))
        primitives.extend(_add_motion(resolved, frames))  # foods still in their containers go in first
        primitives.extend(_mix_motion(resolved, frames))
    elif op in FLIP_OPERATIONS:
        primitives.extend(_flip_motion(resolved, frames))
    elif op in SKIM_OPERATIONS:
        primitives.extend(_skim_motion(resolved, frames))
    elif op in DRAIN_OPERATIONS:  # the pot poured out into the colander in its bowl (planning/drain.py)
        primitives.extend(drain_motion(resolved, frames))
    elif op in TRANSFER_OPERATIONS:
        if _scoops(resolved.tool, frames):  # served out with a ladle: scooped, carried level, poured
            primitives.extend(_ladle_motion(resolved, frames))
        else:
            primitives.extend(_transfer_motion(resolved, frames))
    elif op in HEATER_OPERATIONS or op in WAIT_OPERATIONS:
        primitives.extend(_add_motion(resolved, frames))  # foods still in their containers go in first
        primitives.extend(_heater_motion(resolved))
    elif op in OPERATIONS_WITHOUT_MOTION:
        raise ValueError(f"{op} has no motion")
    else:
        raise ValueError(f"unknown operation {op!r}")
    for lid, container in lid_on:
        primitives.extend(_lid_on_motion(lid, container))
    return TaskMotion(resolved.step, resolved.index, resolved.operation, tuple(primitives))


def library_operations() -> frozenset[str]:
    """Operation ids the library has a motion for (every spec operation whose motion is not `none`)."""
    return (MOVING_OPERATIONS | SEASONING_OPERATIONS | SKIM_OPERATIONS | DRAIN_OPERATIONS | MIXING_OPERATIONS
            | FLIP_OPERATIONS | TRANSFER_OPERATIONS | HEATER_OPERATIONS | WAIT_OPERATIONS | COVER_OPERATIONS)


def recipe_motions(resolved_tasks, frames: FrameQuery | None = None
                   ) -> tuple[tuple[TaskMotion, ...], tuple[SkippedTask, ...]]:
    """Motions for every executable task; the others (but the prerequisites a person does first) as skipped
    with step, operation and reason."""
    motions: list[TaskMotion] = []
    skipped: list[SkippedTask] = []
    for resolved in resolved_tasks:
        if resolved.executable:
            motions.append(task_motion(resolved, frames))
        elif not is_prerequisite(resolved):
            skipped.append(skipped_task(resolved))
    return tuple(motions), tuple(skipped)
