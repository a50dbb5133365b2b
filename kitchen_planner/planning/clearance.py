"""The clearance kept between the arm (gripper and what it holds) and everything else, as data: one margin and a
table of task contacts.

Outside task contacts every moving body (arm link, gripper, held object) keeps :data:`KITCHEN_MARGIN_M` (10 mm)
from everything else.  A *task contact* is a pair that a primitive brings close on purpose (a held bowl's spout
over the container it pours into, a ladle in the pot it scoops from, a turner's blade on the hot plate under the
food, the whisk in the bowl, the fingers round the object they close on): :data:`TASK_CONTACTS` lists them per
primitive kind, each with its own smaller bound, valid during that primitive only.

Both sides read the same table and check it with their own code:

- the planner (:func:`apply_pair_bounds`) writes every pair's bound, plus :data:`PLANNER_ALLOWANCE_M`, into the
  padding of its scene's collision checker before it plans a primitive, so that its minimum-distance constraints
  (:func:`distance_constraint`, bound 0 over distance minus padding), dense re-checks and RRT-Connect all keep
  each pair's own bound;
- the independent verifier (:mod:`kitchen_planner.verification`) looks the pair up with :func:`task_contact_bound`
  in its own model and geometry and refuses a pair that comes closer than its bound.

Lengths m.
"""

from __future__ import annotations

from dataclasses import dataclass

#: The margin a kitchen needs between the arm, the gripper, held objects and everything else (m): the target.
KITCHEN_MARGIN_TARGET_M = 0.010
#: The margin the verifier demands by default outside task contacts (m): the target.
KITCHEN_MARGIN_M = KITCHEN_MARGIN_TARGET_M
#: The margin between the robot's own bodies (arm links, gripper, the held object against the arm) (m): no kitchen
#: object is involved, the bodies move in one known relation, and the wrist folds close to the shoulder to reach
#: containers near the base (the pancake's ladle dipping in the mixing bowl: 3.3 mm between link1 and the gripper;
#: at 2 or 3 mm inverse kinematics finds no pose for that dip).
SELF_MARGIN_M = 0.001
#: What the planner adds to every verified bound (m): its constraints hold at collision points and its re-check at
#: configurations 0.25 deg apart, and a 0.25 deg step moves the far end of a held tool by up to 2.6 mm, so the
#: distance between two checked configurations may dip by about half of that below what they have; and the
#: verifier's own geometry differs from the planner's (the mirrored layout's scoop: link3 at 9.98 mm from the
#: mixing bowl in the verifier with 1.5 mm here), so 2.5 mm.
PLANNER_ALLOWANCE_M = 0.0025
#: What the planner adds to the bound of a held object and what it is lifted off or set down on (m): that distance
#: only grows along a straight lift (shrinks along a set-down), so the sampling allowance is not needed between the
#: checked configurations; what is kept covers the verifier's geometry.  A pan grasped at the end of its handle
#: stands 2 mm over its burner (a 0.007 rad grasp tilt over its 0.28 m): the full allowance refused every lift.
LIFT_ALLOWANCE_M = 0.0005
#: The bound the planner solves against outside task contacts (m).
PLANNER_MARGIN_M = KITCHEN_MARGIN_M + PLANNER_ALLOWANCE_M

#: Roles of objects that hold food (what is poured into, scooped from, mixed in).
CONTAINERS = ("cookware", "ingredient_bowl", "plate")
#: Held-object tokens of :class:`TaskContact`: a role, a model name, or ``*`` (anything held).
ANY = "*"
#: The ``others`` token for the object the gripper closes on or lets go of (the grasp frame the primitive reaches).
GRASPED = "grasped"


@dataclass(frozen=True)
class TaskContact:
    """A pair a primitive brings close on purpose, and the bound it keeps during that primitive only.

    ``primitive`` is the primitive kind (``PlanSegment.primitive``); ``moving`` is ``"held"`` (the held object) or
    ``"gripper"`` (the hand and its fingers); ``held`` names which held objects (roles or model names, ``*`` any;
    ignored for the gripper); ``others`` the other side: roles, ``*`` (any object but the robot) or
    :data:`GRASPED`; ``bound_m`` the smallest distance allowed (0: may touch, never penetrate); ``example`` where the
    recipe needs it.
    """

    primitive: str
    moving: str
    held: tuple[str, ...]
    others: tuple[str, ...]
    bound_m: float
    example: str
    #: What the planner adds to this bound (m; None: PLANNER_ALLOWANCE_M): less where the pair's distance only
    #: grows or shrinks along the primitive's straight move (a lift off the support, a set-down onto it).
    allowance_m: float | None = None


#: Task contacts, per primitive kind (motion_library's primitive names).  Every pair not listed keeps the margin.
TASK_CONTACTS: tuple[TaskContact, ...] = (
    TaskContact("approach", "gripper", (), (GRASPED,), 0.0, "the open fingers round a bowl's rim as they reach it"),
    TaskContact("grab", "gripper", (), (GRASPED,), 0.0, "the fingers closing on the object"),
    TaskContact("release", "gripper", (), (GRASPED,), 0.0, "the fingers opening round the object set down"),
    TaskContact("leave", "gripper", (), (GRASPED,), 0.0, "the open fingers backing off the object let go of"),
    TaskContact("grab", "held", (ANY,), (ANY,), 0.0, "the object on its place while the fingers close on it"),
    TaskContact("release", "held", (ANY,), (ANY,), 0.0, "the object set down while the fingers open"),
    TaskContact("lift", "held", (ANY,), (ANY,), 0.0, "a bowl leaving the table (and its neighbours) it stood on; "
                "a pan lifted by its handle off the burner, its far side 2 mm above it as grasped",
                allowance_m=LIFT_ALLOWANCE_M),
    TaskContact("place", "held", (ANY,), (ANY,), 0.0, "a bowl set down on the table between its neighbours",
                allowance_m=LIFT_ALLOWANCE_M),
    TaskContact("pour", "held", ("ingredient_bowl", "cookware", "ladle", "turner"), CONTAINERS, 0.0,
                "a held bowl's spout over the container it pours into; a ladle or turner emptied over it"),
    TaskContact("add", "held", ("ingredient_bowl", "cookware"), CONTAINERS, 0.0,
                "a held bowl's spout over the container it adds to"),
    TaskContact("scoop", "held", ("ladle",), CONTAINERS + ("table",), 0.0,
                "a ladle in the pot it scoops from (its cup at the bottom, a bowl's thickness above the table)"),
    TaskContact("scoop", "gripper", (), CONTAINERS, 0.003,
                "the hand holding the (short, straight) model ladle over the rim of the pot it scoops from"),
    TaskContact("scoop", "held", ("turner",), CONTAINERS + ("heater",), 0.0,
                "a turner's blade on the hot plate, sliding under the food"),
    TaskContact("flip", "held", ("turner",), CONTAINERS + ("heater",), 0.0,
                "the turner's blade under the food as it turns it over"),
    TaskContact("mix", "held", ("whisk", "turner", "ladle", "spoon", "tongs", "rubber_spatula"), CONTAINERS, 0.0,
                "the whisk in the bowl; a turner, tongs or spatula stirring the pan"),
    TaskContact("wipe", "held", ("paper_towel",), CONTAINERS + ("heater",), 0.0,
                "folded kitchen paper held level on the floor of the pan it wipes (planning/wiping.py)"),
    TaskContact("cover", "held", ("lid",), ("cookware", "heater"), 0.0,
                "a lid lowered onto (or lifted off) the rim of the pot or pan it covers, or the hot plate's lip"),
)


def task_contact_bound(primitive: str, moving: str, held_role: str | None, held_model: str | None,
                       other_role: str | None, other_is_grasped: bool = False,
                       table: tuple[TaskContact, ...] = TASK_CONTACTS) -> TaskContact | None:
    """The task contact (smallest bound) covering this pair during ``primitive``, None when the margin applies.

    ``moving``: ``"held"`` or ``"gripper"``; ``held_role``/``held_model`` the held object's role and model name;
    ``other_role`` the other object's role (None: the robot itself, never a task contact); ``other_is_grasped``:
    the other object is the one the gripper closes on or lets go of in this primitive.
    """
    if other_role is None:
        return None
    best = None
    for contact in table:
        if contact.primitive != primitive or contact.moving != moving:
            continue
        if moving == "held" and not (ANY in contact.held or held_role in contact.held or held_model in contact.held):
            continue
        grasped = other_is_grasped and GRASPED in contact.others
        if not (ANY in contact.others or other_role in contact.others or grasped):
            continue
        if best is None or contact.bound_m < best.bound_m:
            best = contact
    return best


@dataclass(frozen=True)
class Clearance:
    """Collision bounds of the planner (m).

    The per-pair bounds (margin, task contacts) live in the collision checker's padding (:func:`apply_pair_bounds`);
    ``min_distance_m`` is the lower bound on distance minus padding that IK and trajectory optimisation impose
    (0: every pair at its own bound), ``contact_distance_m`` the same for key poses the planner treats as contacts
    (0: the table already lowers those pairs), ``influence_distance_m`` how far beyond its bound a pair is
    considered, ``margin_m`` the margin outside task contacts, ``allowance_m`` what the planner adds to each bound,
    ``self_margin_m`` the margin between the robot's own bodies.
    """

    min_distance_m: float = 0.0
    influence_distance_m: float = 0.03
    contact_distance_m: float = 0.0
    margin_m: float = KITCHEN_MARGIN_M
    allowance_m: float = PLANNER_ALLOWANCE_M
    self_margin_m: float = SELF_MARGIN_M


DEFAULT_CLEARANCE = Clearance()

_CHAIN = ("base_link", "link1", "link2", "link3", "link4", "link5", "link6")


#: The role of a food body in a scene (a pancake on the hot plate: scene.FoodBody).
FOOD = "food"


def _objects_of(layout, foods=()) -> dict[str, tuple[str, str]]:
    objects = {placed.name: (placed.role, placed.model_name) for placed in layout.objects}
    objects.update({food.name: (FOOD, food.model_url.rsplit("/", 1)[-1].removesuffix(".sdf")) for food in foods})
    return objects


def grasped_objects(primitive) -> frozenset[str]:
    """Objects whose grasp frame the primitive's key poses reach, or that it grabs or releases (not the held one)."""
    names = {key.reference for key in getattr(primitive, "key_poses", ()) if key.frame == "grasp"}
    if getattr(primitive, "grasp_object", None):
        names.add(primitive.grasp_object)
    held = getattr(primitive, "held", None)
    return frozenset(n for n in names if n != held) if getattr(primitive, "name", "") not in ("lift", "place") \
        else frozenset(names)


def pair_bounds(scene, primitive_name: str, grasped: frozenset[str] = frozenset(),
                clearance: Clearance = DEFAULT_CLEARANCE):
    """The planner's padding matrix for ``scene`` (a KitchenScene) during a primitive: every pair of a moving body
    (arm, gripper, held object) and anything else at the margin or its task contact's bound, the robot's own pairs
    at the self margin, each plus the allowance; the held object against the hand holding it at 0."""
    import numpy as np
    from pydrake.multibody.tree import BodyIndex

    plant = scene.plant
    objects = _objects_of(scene.layout, getattr(scene, "foods", ()))
    carried = set(getattr(scene, "carried_foods", ()))  # food riding on the held object: checked as part of it
    robot_name, gripper_name = plant.GetModelInstanceName(scene.robot), plant.GetModelInstanceName(scene.gripper)
    held = scene.held_name
    held_role, held_model = objects.get(held, (None, None)) if held else (None, None)
    n = plant.num_bodies()
    owner, chain = [], []
    for i in range(n):
        body = plant.get_body(BodyIndex(i))
        name = plant.GetModelInstanceName(body.model_instance())
        owner.append(name)
        if name == robot_name and body.name() in _CHAIN:
            chain.append(_CHAIN.index(body.name()))
        elif name == gripper_name:
            chain.append(len(_CHAIN))
        else:
            chain.append(None)
    margin = clearance.margin_m + clearance.allowance_m
    self_margin = clearance.self_margin_m + clearance.allowance_m
    padding = np.zeros((n, n))
    for a in range(n):
        for b in range(a + 1, n):
            robot_a = owner[a] in (robot_name, gripper_name)
            robot_b = owner[b] in (robot_name, gripper_name)
            held_a = held is not None and (owner[a] == held or owner[a] in carried)
            held_b = held is not None and (owner[b] == held or owner[b] in carried)
            moving_a, moving_b = robot_a or held_a, robot_b or held_b
            if not (moving_a or moving_b):
                continue
            value = margin
            if moving_a and moving_b:  # the robot against itself or the held object
                if not (robot_a or robot_b):
                    value = 0.0  # the held object and the food it carries (welded: filtered)
                elif robot_a and robot_b:
                    value = self_margin  # (the checker filters adjacent links; the verifier also skips near ones)
                else:
                    arm = a if robot_a else b
                    value = 0.0 if chain[arm] >= len(_CHAIN) - 1 else self_margin  # the hand holding it: 0
            else:
                mover, other = (a, b) if moving_a else (b, a)
                other_role = objects.get(owner[other], (None, None))[0]
                # the hand (gripper model) or the held object; the arm's links keep the margin, as the verifier has it
                side = "held" if owner[mover] in carried | {held} else "gripper" if owner[mover] == gripper_name else None
                contact = None if side is None else task_contact_bound(primitive_name, side, held_role, held_model,
                                                                       other_role, owner[other] in grasped)
                if contact is not None:
                    value = contact.bound_m + (clearance.allowance_m if contact.allowance_m is None
                                               else min(contact.allowance_m, clearance.allowance_m))
            padding[a, b] = padding[b, a] = value
    return padding


def apply_pair_bounds(scene, primitive, clearance: Clearance = DEFAULT_CLEARANCE) -> None:
    """Write the bounds of ``primitive`` (a motion_library Primitive, or a primitive kind such as ``"home"``) into
    the padding of ``scene``'s collision checker; every check and constraint of the planner then keeps them."""
    name = primitive if isinstance(primitive, str) else primitive.name
    grasped = frozenset() if isinstance(primitive, str) else grasped_objects(primitive)
    key = (name, grasped, clearance)
    if scene.pair_bounds_key == key:
        return
    scene.checker.SetPaddingMatrix(pair_bounds(scene, name, grasped, clearance))
    scene.pair_bounds_key = key


def distance_constraint(scene, clearance: Clearance = DEFAULT_CLEARANCE, bound_m: float | None = None):
    """A MinimumDistanceLowerBoundConstraint over ``scene``'s collision checker: every pair's distance less its
    padding (its bound, :func:`apply_pair_bounds`) at least ``bound_m`` (default ``clearance.min_distance_m``)."""
    from pydrake.multibody.inverse_kinematics import MinimumDistanceLowerBoundConstraint

    bound = clearance.min_distance_m if bound_m is None else bound_m
    if scene.clearance_context is None:  # one per scene, kept alive with it (constraints are evaluated one at a time)
        scene.clearance_context = scene.checker.MakeStandaloneModelContext()
    context = scene.clearance_context
    return MinimumDistanceLowerBoundConstraint(scene.checker, bound, context, None, clearance.influence_distance_m)


#: Primitive kinds with task contacts of a held object (what the planner's key poses treat as contacts).
TASK_CONTACT_PRIMITIVES = tuple(sorted({c.primitive for c in TASK_CONTACTS}))
