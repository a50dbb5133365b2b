"""A kitchen composed from what a recipe needs (``plan`` without ``--layout``; ``kitchen-planner layout``).

Pipeline: resolve the recipe in a *virtual kitchen* holding one of every piece the motion library can
use (two burners with a frying pan and a pot on them, a hot plate, a mixing bowl, a small dish, a
plate, the tools, a lid for the pot and one for the pan) and one container per ingredient; keep the
pieces that some executable task uses (and the burner under used cookware); group the ingredients that
leave their containers together (:func:`ingredient_groups`: one container per prepared ingredient or
group; on a crowded table the small groups go into prep cups standing in the slots of ingredient trays); then
place everything round the robot where the arm reaches it with clearance, checking each candidate with
``scene.validate_layout`` (inverse kinematics and collision) before any planning.  The result is an
ordinary :class:`~kitchen_planner.planning.layout.Layout`: ``layout_to_yaml`` writes it as model
directives a user can edit and pass back with ``--layout`` (its ``# contents:`` comments keep the
mise-en-place).

Placement is deterministic per ``seed``; seeds 1, 2, ... give other valid arrangements of the same
kitchen (the "generated layouts" the measurements use).
"""

from __future__ import annotations

import functools
import math
import random
from dataclasses import dataclass, replace

from kitchen_planner.errors import SceneError
from kitchen_planner.planning.layout import (GRIPPER_MODEL, MODEL_ROLES, PACKAGE_PREFIX, TRAY_SLOTS, Layout,
                                             PlacedObject, footprint_circles_at, grasp_zone_at, parse_layout,
                                             layout_to_yaml, slot_pose)
from kitchen_planner.types import RecipeAnalysis

#: Height of a burner's cooking surface, where cookware on it stands (m; hot_plate.sdf).
BURNER_SURFACE_M = 0.035
#: Distance ranges (m) from the robot's base axis for each model's reference point.
PLACEMENT_RADIUS = {"hot_plate": (0.27, 0.33), "mixing_bowl": (0.21, 0.34), "bag_stand": (0.21, 0.34), "plate": (0.21, 0.34),
                    "small_bowl": (0.19, 0.42), "discard_bowl": (0.21, 0.36), "whisk": (0.24, 0.32), "ladle": (0.24, 0.32),
                    "turner": (0.24, 0.32), "tongs": (0.24, 0.32), "rubber_spatula": (0.24, 0.32),
                    "spoon": (0.24, 0.32), "paper_towel": (0.24, 0.32), "pot_lid": (0.30, 0.38), "pan_lid": (0.30, 0.38),
                    "hot_plate_lid": (0.28, 0.34),
                    "prep_cup": (0.21, 0.42), "ingredient_tray": (0.22, 0.40),
                    "heatproof_dish": (0.35, 0.39), "mug": (0.32, 0.40), "ramekin": (0.32, 0.40),
                    "colander": (0.21, 0.34), "drain_bowl": (0.23, 0.34), "baking_tray": (0.365, 0.375),
                    "microwave": (0.36, 0.38), "oven": (0.36, 0.38)}
#: Largest |angle| from the front (rad) for heaters, and for everything else (joint1 turns +-160 deg).
HEATER_ANGLE_RAD = math.radians(45.0)
OTHER_ANGLE_RAD = math.radians(155.0)
#: No footprint closer than this to the base axis, none beyond the table's edge (m).
ROBOT_KEEP_OUT_M = 0.11
TABLE_EDGE_M = 0.48
#: An appliance (role ``appliance``: a microwave 0.26 m deep) is too deep for the radial edge: its footprint need only
#: stay on the square table (1.0 m, half of it each side of the robot, less FOOTPRINT_GAP_M), which leaves it room
#: towards the table's corners.
TABLE_HALF_M = 0.5
#: An appliance's opening faces this far (rad) from the robot's base: facing the base, its front is 0.25 m from the
#: base axis and a container held by its side handle (0.09 m from its centre) can be neither outside the opening
#: nor set down inside it within the arm's reach; turned aside by 60 deg, the container slides in along the table
#: with the gripper 0.31-0.33 m from the base (planning/appliances.py).
APPLIANCE_TURN_RAD = math.radians(60.0)
#: The turn of an appliance whose loaded container is deeper, by model: the oven's tray (0.20 m, held at its front
#: edge) waits in front of the opening 0.40 m from the oven's centre, beyond the arm turned 60 deg aside; at 45 deg
#: the loading poses are reached (tests/test_oven11.py).
APPLIANCE_TURNS_RAD = {"oven": math.radians(45.0)}
#: Largest |angle| from the front (rad) of an appliance's reference point: its opening turned aside, the pose in front
#: of it lies up to about 35 deg farther round, which must stay within joint1's +-160 deg (placed at 178 deg, the
#: webstyle dev a22 microwave's front pose had no IK).
APPLIANCE_ANGLE_RAD = math.radians(100.0)
#: Gap kept between footprints (m).
FOOTPRINT_GAP_M = 0.015
#: Greedy placements tried, arrangements checked by IK and collision at most, the placement grid's step (m).
PLACEMENT_TRIES = 100
ARRANGEMENTS = 12
GRID_STEP_M = 0.02
#: When the table has no room for every piece, each smaller kitchen (a piece left out, or the ingredient containers
#: merged) gets this many greedy placements (counts, not times: placement stays deterministic per seed).
SHRINK_TRIES = 30
#: Up to this many ingredient containers stand on the table as small bowls of their own (the paper's kitchen has six);
#: more, or a table with no room for the bowls, and the containers holding at most CUP_MAX_INGREDIENTS prepared
#: ingredients become prep cups in ingredient trays (a row of cups per tray: less table area per container), larger
#: groups keep a small bowl.
FREE_CONTAINERS_MAX = 6
CUP_MAX_INGREDIENTS = 2
#: The placing orders on a crowded table (ingredient trays in use), by role, the greedy placements alternating
#: between them: heaters with their cookware first (and an appliance: the largest footprint), then the tools (long:
#: each needs a free radial strip) before the
#: large round pieces, the trays and the bowls, or after them (in the gaps); every piece packed ring by ring from the
#: front.  (Measured, seed 0, 10 greedy placements each: the one-pot tests/data/fixtures/twenty_ingredients.txt fits
#: everything 6 times with the tools first, never with them last; a two-burner twenty-ingredient kitchen gets
#: further with them last.)
CROWDED_ORDERS = ({"heater": 0, "appliance": 0, "tool": 1, "plate": 2, "lid": 2, "cookware": 2, "discard": 2,
                   "tray": 3, "ingredient_bowl": 4},
                  {"heater": 0, "appliance": 0, "plate": 1, "lid": 1, "cookware": 1, "discard": 1, "tray": 2,
                   "ingredient_bowl": 3, "tool": 4})
#: Ingredient containers fill the table in sectors of this angle, the front one first (rad).
RING_SECTOR_RAD = math.radians(60.0)

_ROBOT_PARTS = (
    PlacedObject("vp6242", PACKAGE_PREFIX + "vp6242.sdf", None, None, (0.0, 0.0, 0.0, 0.0), "robot"),
    PlacedObject("table", PACKAGE_PREFIX + "table.sdf", None, None, (0.0, 0.0, 0.0, 0.0), "table"),
)


@dataclass(frozen=True)
class _Piece:
    """A piece of the virtual kitchen: instance name, model stem, vocabulary word (None: the model's own)."""

    name: str
    model: str
    code_type: str | None = None
    word: str | None = None
    on: str | None = None  # the burner it stands on


#: Heaters the table has room for in front of the robot (within HEATER_ANGLE_RAD), and the piece that a third
#: one would carry: the second pot, used only where it needs no third heater.
MAX_HEATERS = 2
SECOND_POT = "pot_2"


#: Every piece the motion library can use, in placement order.
VIRTUAL_PIECES = (
    _Piece("burner_1", "hot_plate", "E", "コンロ"),
    _Piece("burner_2", "hot_plate", "E", "コンロ"),
    _Piece("hot_plate", "hot_plate", "E", "ホットプレート"),
    _Piece("frying_pan", "frying_pan", on="burner_1"),
    _Piece("pot", "pot", on="burner_2"),
    _Piece("mixing_bowl", "mixing_bowl"),
    _Piece("bag_stand", "bag_stand"),  # a food bag held open in its stand (ポリ袋)
    _Piece("small_dish", "small_bowl", "U", "小鉢"),
    _Piece("plate", "plate"),
    _Piece("whisk", "whisk"),
    _Piece("ladle", "ladle"),
    _Piece("turner", "turner"),
    _Piece("tongs", "tongs"),
    _Piece("rubber_spatula", "rubber_spatula"),
    _Piece("spoon", "spoon"),
    _Piece("paper_towel", "paper_towel"),  # a pan wiped with folded kitchen paper (planning/wiping.py)
    _Piece("pot_lid", "pot_lid"),
    _Piece("pan_lid", "pan_lid"),
    _Piece("hot_plate_lid", "hot_plate_lid"),  # covers the hot plate (蓋をして焼く on the griddle)
    _Piece("discard_bowl", "discard_bowl"),  # skimmed scum is emptied into it (planning/skimming.py)
    # a second pot, for a step done while the first pot cooks on (煮込んでいる間に…ゆでる; objects.ObjectDatabase.entering)
    _Piece("pot_2", "pot", on="hot_plate"),
    # side-handled containers (a microwave is loaded with them) and the appliance the robot loads
    _Piece("heatproof_dish", "heatproof_dish"),
    _Piece("mug", "mug"),
    _Piece("ramekin", "ramekin"),
    # a colander standing in the bowl that catches the water: food boiled in a pot is drained into it (drain.py)
    _Piece("drain_bowl", "drain_bowl"),
    _Piece("colander", "colander", on="drain_bowl"),
    _Piece("microwave", "microwave", "E", "電子レンジ"),
    # the oven the robot loads (its E words オーブン, トースター: vocab/planning/models.tsv) and the tray that goes in
    # (天板; a sheet laid on it, アルミ箔 or クッキングシート, is its lining)
    _Piece("baking_tray", "baking_tray", "U", "天板"),
    _Piece("oven", "oven"),
)


@dataclass(frozen=True)
class Kitchen:
    """A composed kitchen: the layout, what went into it and why, and the mise-en-place."""

    layout: Layout
    pieces: tuple[str, ...]
    ingredient_groups: tuple[tuple[str, ...], ...]
    seed: int
    left_out: tuple[tuple[str, str], ...] = ()  # (piece, why) left out because the table had no room
    lost_tasks: tuple[tuple[int, str], ...] = ()  # (step, operation) executable with every piece, not in this kitchen

    def yaml(self, header: str = "") -> str:
        """The kitchen as model directives (``kitchen-planner layout``)."""
        return layout_to_yaml(self.layout, header)

    def left_out_lines(self) -> tuple[str, ...]:
        """What the table had no room for, and the steps skipped for it, as lines for the user (none when every
        piece the recipe needs is placed)."""
        if not self.left_out:
            return ()
        lines = [f"the composed kitchen (seed {self.seed}) leaves out {name}: {why}" for name, why in self.left_out]
        if self.lost_tasks:
            lines.append("skipped for want of room: " + ", ".join(f"step {step} ({operation})"
                                                                   for step, operation in self.lost_tasks))
        return tuple(lines)


def _placed(piece: _Piece, vocab: dict, pose=(0.0, 0.0, 0.0, 0.0), contents=()) -> PlacedObject:
    from kitchen_planner.planning.layout import MODEL_ROLES

    url = f"{PACKAGE_PREFIX}{piece.model}.sdf"
    role = MODEL_ROLES[piece.model]
    rows = vocab.get(url, [])
    code_type, word = (piece.code_type, piece.word) if piece.word else \
        ((rows[0].code_type, rows[0].word) if rows and role != "ingredient_bowl" else (None, None))
    if piece.word and role == "ingredient_bowl":
        role = "cookware"
    aliases = (word,) if piece.word else tuple(r.word for r in rows) if word else ()
    return PlacedObject(piece.name, url, code_type, word, tuple(pose), role, aliases, 0, tuple(contents))


def _vocab():
    from kitchen_planner.planning.layout import _vocab_by_model

    return _vocab_by_model()


def _virtual_layout(pieces, groups: tuple[tuple[str, ...], ...]) -> Layout:
    """Pieces and ingredient containers at abstract poses (cookware on its burner): for resolution only."""
    vocab = _vocab()
    objects = list(_ROBOT_PARTS)
    poses = {}
    for k, piece in enumerate(pieces):
        if piece.on is not None and piece.on in poses:
            x, y, _, _ = poses[piece.on]
            pose = (x, y, BURNER_SURFACE_M, 0.0)
        else:
            pose = (1.0 * (k + 1), 0.0, 0.0, 0.0)  # far apart: nothing stands on anything else
        poses[piece.name] = pose
        objects.append(_placed(piece, vocab, pose))
    for k, group in enumerate(groups, start=1):
        objects.append(_placed(_Piece(f"ingredient_{k}", "small_bowl"), vocab, (-1.0 * k, 0.0, 0.0, 0.0), group))
    return Layout(path="<virtual kitchen>", objects=tuple(objects))


def _resolve(layout: Layout, analysis: RecipeAnalysis):
    from kitchen_planner.planning.objects import ObjectDatabase, resolve_recipe

    database = ObjectDatabase.from_layout(layout, analysis)
    return resolve_recipe(database, analysis)


def ingredient_groups(analysis: RecipeAnalysis) -> tuple[tuple[str, ...], ...]:
    """The ingredients grouped by the task that first takes them out of their containers.

    Resolved in the virtual kitchen with one container each: ingredients that the same task moves
    first (「Aを加える」 moving 醤油, みりん, 砂糖) can share a container; ingredients no executable task
    moves share one last group.  In recipe order.
    """
    from kitchen_planner.planning.objects import kitchen_ingredients

    names = kitchen_ingredients(analysis)
    layout = _virtual_layout(VIRTUAL_PIECES, tuple((n,) for n in names))
    resolved, _ = _resolve(layout, analysis)
    container_of = {f"ingredient_{k}": name for k, name in enumerate(names, start=1)}
    first_move: dict[str, tuple[int, int]] = {}
    for task in resolved:
        if not task.executable:
            continue
        for source in task.sources:
            name = container_of.get(source)
            if name is not None and name not in first_move:
                first_move[name] = (task.step, task.index)
    groups: dict[object, list[str]] = {}
    for name in names:
        groups.setdefault(first_move.get(name, "unmoved"), []).append(name)
    ordered = [tuple(g) for key, g in groups.items() if key != "unmoved"]
    if "unmoved" in groups:
        ordered.append(tuple(groups["unmoved"]))
    return tuple(ordered)


def ingredient_groups_by_step(analysis: RecipeAnalysis, groups) -> tuple[tuple[str, ...], ...]:
    """``groups`` with those first taken out in the same step merged (fewer containers, for a table with no room
    for one per group); the unmoved group stays last.  Each task still takes only the foods it names."""
    names = [n for g in groups for n in g]
    resolved, _ = _resolve(_virtual_layout(VIRTUAL_PIECES, groups), analysis)
    container_of = {f"ingredient_{k}": k - 1 for k in range(1, len(groups) + 1)}
    step_of: dict[int, int] = {}
    for task in resolved:
        if task.executable:
            for source in task.sources:
                if source in container_of:
                    step_of.setdefault(container_of[source], task.step)
    merged: dict[object, list[str]] = {}
    for k, group in enumerate(groups):
        merged.setdefault(step_of.get(k, "unmoved"), []).extend(group)
    ordered = [tuple(g) for key, g in merged.items() if key != "unmoved"]
    if "unmoved" in merged:
        ordered.append(tuple(merged["unmoved"]))
    assert sorted(n for g in ordered for n in g) == sorted(names)
    return tuple(ordered)


def needed_pieces(analysis: RecipeAnalysis, groups) -> tuple[_Piece, ...]:
    """The virtual kitchen's pieces the recipe names (its E, U and T words), those some executable task
    uses (implied cookware, default tools), and the burners under used cookware."""
    from kitchen_planner.planning.sheets import sheet_of
    from kitchen_planner.planning.skimming import task_uses
    from kitchen_planner.types import CodeType

    layout = _virtual_layout(VIRTUAL_PIECES, groups)
    resolved, snapshots = _resolve(layout, analysis)
    used: set[str] = set()
    for task in resolved:
        if task.executable:
            used.update(n for n in (task.target, task.tool, task.heater, *task.sources, *task_uses(task)) if n)
    database = snapshots[0]
    for _, task in analysis.tasks:
        default_tool = database.default_tool_for(task.operation)
        if default_tool is not None:
            used.add(default_tool.name)
        for code in task.of_type(CodeType.E, CodeType.U, CodeType.T):
            if code.type is CodeType.U and sheet_of(database, code.word) is not None:
                continue  # a sheet needs its tray only where an executable task works on it (planning/sheets.py)
            named = database.find_word(code.type.value, code.word)
            if named is not None:
                used.add(named.name)
    by_name = {p.name: p for p in VIRTUAL_PIECES}
    for name in list(used):
        piece = by_name.get(name)
        if piece is not None and piece.on:
            used.add(piece.on)
    heaters = [p for p in VIRTUAL_PIECES if p.name in used and p.model == "hot_plate"]
    if SECOND_POT in used and len(heaters) > MAX_HEATERS:
        # no room in front of the robot for a third heater: no second pot (its tasks are skipped with the reason)
        used -= {SECOND_POT, by_name[SECOND_POT].on}
    return tuple(p for p in VIRTUAL_PIECES if p.name in used)


def compose_kitchen(analysis: RecipeAnalysis, seed: int = 0, *, validate: bool = True) -> Kitchen:
    """The kitchen ``analysis`` needs, placed round the robot (SceneError E515 when no arrangement fits).

    Up to FREE_CONTAINERS_MAX ingredient containers are small bowls, then (no room for them) the small groups go
    into prep cups on ingredient trays (:func:`_container_units`); more containers, trays first, then bowls.  When
    the table has no room for every piece either way, there are two ways to a smaller kitchen: leave pieces out one
    at a time (:func:`roomier`: those whose tasks the rest of the kitchen can still do first, tongs when the turner
    stirs the pan, then those costing the fewest tasks, a lid: its cover steps are skipped with the reason), or
    merge the containers of the ingredients first used in one step (:func:`ingredient_groups_by_step`) and leave
    pieces out of that kitchen the same way.  The kitchens are tried best first (:func:`_smaller_kitchens`): the
    one keeping the most executable tasks, on a tie the one with containers unmerged and fewer pieces left out;
    ``Kitchen.left_out`` says which pieces went and why.  E515, with the first arrangement's reason, when no
    kitchen either way fits."""
    first_error: SceneError | None = None
    whole = None
    for groups, pieces, left_out in _smaller_kitchens(analysis):
        whole = whole or (pieces, groups)
        modes = (False, True) if len(groups) <= FREE_CONTAINERS_MAX else (True, False)  # trays: prep cups on trays
        for trays in modes:
            try:
                kitchen = _placed_kitchen(analysis, pieces, groups, seed, validate,
                                          PLACEMENT_TRIES if not left_out else SHRINK_TRIES, trays=trays)
            except SceneError as error:
                first_error = first_error or error
                continue
            if not left_out:
                return kitchen
            return replace(kitchen, left_out=tuple(left_out), lost_tasks=_lost_tasks(analysis, whole, pieces, groups))
    raise first_error


def _lost_tasks(analysis: RecipeAnalysis, whole, pieces, groups) -> tuple[tuple[int, str], ...]:
    """(step, operation) of the tasks executable in the kitchen of every needed piece (``whole``: its pieces and
    ingredient groups) but not in the kitchen of ``pieces`` and ``groups``, in recipe order."""
    kept = _executable_tasks(analysis, pieces, groups)
    resolved, _ = _resolve(_virtual_layout(*whole), analysis)
    return tuple((task.step, task.operation) for task in resolved
                 if task.executable and (task.step, task.index) not in kept)


def _smaller_kitchens(analysis: RecipeAnalysis):
    """(ingredient groups, pieces, pieces left out with why) to place, best first: the full kitchen, then, in order
    of the executable tasks each keeps (most first; ties: containers unmerged, then fewer pieces left out), the
    kitchens with one more piece left out (:func:`roomier`) of either ingredient grouping: one container per group
    (:func:`ingredient_groups`) or one per step that first takes them out (:func:`ingredient_groups_by_step`).  A
    kitchen's task count only falls as pieces go, so the first one that fits keeps the most tasks of them all."""
    groups = ingredient_groups(analysis)
    pieces = needed_pieces(analysis, groups)
    yield groups, pieces, []  # the whole kitchen first: nothing more to work out when it fits
    chains = [_KitchenChain(groups, pieces, [], len(_executable_tasks(analysis, pieces, groups)), merged=False)]
    merged = ingredient_groups_by_step(analysis, groups)
    if len(merged) < len(groups):
        pieces = needed_pieces(analysis, merged)
        chains.append(_KitchenChain(merged, pieces, [], len(_executable_tasks(analysis, pieces, merged)), merged=True))
    advanced = {0}  # chains whose current kitchen has been tried
    while chains:
        for k in advanced:  # the next kitchen of each chain whose last one was tried
            chain = chains[k]
            smaller = roomier(analysis, chain.pieces, chain.groups)
            if smaller is None:
                chain.tasks_kept = -1  # exhausted
                continue
            chain.pieces, dropped, why = smaller
            chain.left_out = chain.left_out + [(dropped, why)]
            chain.tasks_kept = len(_executable_tasks(analysis, chain.pieces, chain.groups))
        chains = [c for c in chains if c.tasks_kept >= 0]
        if not chains:
            return
        best = min(range(len(chains)), key=lambda k: (-chains[k].tasks_kept, chains[k].merged, len(chains[k].left_out)))
        yield chains[best].groups, chains[best].pieces, list(chains[best].left_out)
        advanced = {best}


@dataclass
class _KitchenChain:
    """One way to a smaller kitchen as :func:`_smaller_kitchens` walks it: its ingredient grouping, the pieces of
    its current kitchen, the pieces left out so far (with why), the executable tasks that kitchen keeps (-1 once
    no piece more can go) and whether the ingredient containers are merged by step."""

    groups: list
    pieces: list
    left_out: list
    tasks_kept: int
    merged: bool


def _executable_tasks(analysis: RecipeAnalysis, pieces, groups) -> frozenset[tuple[int, int]]:
    """(step, task index) of the tasks executable in a kitchen of ``pieces``."""
    resolved, _ = _resolve(_virtual_layout(pieces, groups), analysis)
    return frozenset((task.step, task.index) for task in resolved if task.executable)


def roomier(analysis: RecipeAnalysis, pieces, groups):
    """(pieces without one, its name, why) for a table with no room for all of ``pieces``: the piece whose
    absence costs the fewest executable tasks (ties: the largest footprint), never a heater or the cookware
    on one; None when no piece can go without losing every task."""
    from kitchen_planner.planning.layout import FOOTPRINTS

    full = _executable_tasks(analysis, pieces, groups)
    models = {p.name: p.model for p in pieces}
    choices = []
    for piece in pieces:
        if piece.model == "hot_plate" or (piece.on is not None and models.get(piece.on) == "hot_plate"):
            continue
        # a stand goes with what stands on it (the colander in its drain bowl), and that with its stand
        gone = {piece.name, piece.on} | {p.name for p in pieces if p.on == piece.name}
        rest = tuple(p for p in pieces if p.name not in gone)
        kept = _executable_tasks(analysis, rest, groups)
        area = sum(r * r for _, _, r in FOOTPRINTS.get(piece.model, ()))
        choices.append((len(full - kept), -area, piece.name, rest, kept & full))  # tasks lost, not net change
    choices = [c for c in choices if c[4]]
    if not choices:
        return None
    cost, _, name, rest, _ = min(choices, key=lambda c: c[:3])
    why = ("no room on the table; the rest of the kitchen does its tasks" if cost == 0 else
           f"no room on the table; the {cost} task{'s' if cost != 1 else ''} needing it "
           f"{'are' if cost != 1 else 'is'} skipped")
    return rest, name, why


def _placed_kitchen(analysis: RecipeAnalysis, pieces, groups, seed: int, validate: bool,
                    tries: int = PLACEMENT_TRIES, trays: bool = False) -> Kitchen:
    """``pieces`` and the ingredient containers placed round the robot (SceneError E515 when nothing fits
    in ``tries`` greedy placements); ``trays``: small groups in prep cups on ingredient trays."""
    rng = random.Random(seed)
    vocab = _vocab()
    last_error: SceneError | None = None
    checked = 0
    homeless: dict[str, int] = {}  # piece -> greedy placements in which it found no place
    for attempt in range(tries):
        if checked == ARRANGEMENTS:
            break
        objects = _arrange(pieces, groups, vocab, rng, trays, CROWDED_ORDERS[attempt % len(CROWDED_ORDERS)])
        if isinstance(objects, str):
            homeless[objects] = homeless.get(objects, 0) + 1
            continue
        checked += 1
        layout = Layout(path=f"composed:{analysis.recipe.name}:{seed}", objects=tuple(_ROBOT_PARTS) + tuple(objects),
                        gripper_model_url=f"{PACKAGE_PREFIX}{GRIPPER_MODEL}.sdf")
        layout = _reloaded(layout)
        if not validate:
            return Kitchen(layout, tuple(p.name for p in pieces), groups, seed)
        try:
            from kitchen_planner.planning.scene import validate_layout

            validate_layout(layout)
        except SceneError as error:
            last_error = error
            continue
        return Kitchen(layout, tuple(p.name for p in pieces), groups, seed)
    why = f" (last check: {last_error.message})" if last_error else ""
    if homeless:
        name = max(homeless, key=homeless.get)
        why += (f"; {name} found no place clear of the rest in {homeless[name]} of "
                f"{sum(homeless.values())} greedy placements that failed")
    how = " (small groups in prep cups on ingredient trays)" if trays else ""
    raise SceneError(f"no arrangement of the {len(pieces)} pieces and {len(groups)} ingredient containers{how} that "
                     f"{analysis.recipe.name} needs fits round the robot{why}", path=f"composed:{seed}", code="E515")


def _reloaded(layout: Layout) -> Layout:
    """The layout as ``--layout`` would read it back (lines numbered, names checked by the reader)."""
    text = layout_to_yaml(layout)
    reread = parse_layout(text, layout.path)
    return reread


def _candidates(obj: PlacedObject, rng: random.Random, limit: float, packed: str | None,
                side: float = 1.0) -> list[tuple[float, float, float, float]]:
    """Poses (x, y, z, yaw) on a polar grid (radius step GRID_STEP_M, arc step GRID_STEP_M) within ``limit`` of the
    front, facing the robot.  ``packed``: ``"rings"`` sector by sector of RING_SECTOR_RAD from the front, each from
    the inside out (ingredient containers fill the table densely, the first ones near the heaters in front);
    ``"sweep"`` angle first from ``side`` (-1: the right, +1: the left; burners side by side); None: random
    order (pieces spread differently per seed)."""
    low, high = PLACEMENT_RADIUS[obj.model_name]
    poses = []
    radius = low
    while radius <= high + 1e-9:
        count = int(2 * limit * radius / GRID_STEP_M)
        offset = rng.uniform(0.0, 1.0)
        for k in range(count + 1):
            angle = -limit + 2 * limit * min(1.0, (k + offset) / max(count, 1))
            poses.append((radius, angle))
        radius += GRID_STEP_M
    if packed == "rings":
        poses.sort(key=lambda pose: (int(abs(pose[1]) / RING_SECTOR_RAD), round(pose[0], 4), side * pose[1]))
    elif packed == "sweep":
        poses.sort(key=lambda pose: (round(-side * pose[1], 2), pose[0]))
    else:
        rng.shuffle(poses)
    return [(r * math.cos(a), r * math.sin(a), 0.0, a) for r, a in poses]


@dataclass(frozen=True)
class _TableShapes:
    """What a placed piece occupies on the table: its footprint circles, the room its grasp needs (circles; world,
    m), and one circle round both (a cheap first test: pieces whose bounding circles lie FOOTPRINT_GAP_M apart
    cannot clash)."""

    name: str
    footprint: tuple[tuple[float, float, float], ...]
    grasp_room: tuple[tuple[float, float, float], ...]
    x: float
    y: float
    radius: float


@functools.lru_cache(maxsize=None)
def _model_shapes(model: str):
    """(footprint circles, grasp-room circles, bounding radius) of ``model`` in its own frame (m)."""
    footprint = tuple(footprint_circles_at(model, (0.0, 0.0, 0.0, 0.0)))
    room = tuple(grasp_zone_at(model, (0.0, 0.0, 0.0, 0.0)))
    radius = max((math.hypot(cx, cy) + r for cx, cy, r in footprint + room), default=0.0)
    return footprint, room, radius


def _table_shapes(name: str, model: str, pose) -> _TableShapes:
    footprint, room, radius = _model_shapes(model)
    x, y, _, yaw = pose
    c, s = math.cos(yaw), math.sin(yaw)
    return _TableShapes(name, tuple((x + c * cx - s * cy, y + s * cx + c * cy, r) for cx, cy, r in footprint),
                        tuple((x + c * cx - s * cy, y + s * cx + c * cy, r) for cx, cy, r in room), x, y, radius)


def _overlap(first, second, margin: float) -> bool:
    for xa, ya, ra in first:
        for xb, yb, rb in second:
            if math.hypot(xa - xb, ya - yb) < ra + rb + margin:
                return True
    return False


class _Table:
    """The pieces placed so far (their table shapes, computed once each), for the greedy placement's checks."""

    def __init__(self) -> None:
        self.shapes: list[_TableShapes] = []

    def add(self, placed: PlacedObject) -> None:
        self.shapes.append(_table_shapes(placed.name, placed.model_name, placed.pose))

    def fits(self, name: str, model: str, pose, ignore=()) -> bool:
        """Whether model ``model`` at ``pose`` stays on the table, off the robot, FOOTPRINT_GAP_M clear of every
        placed footprint (but ``ignore``'s), out of the room every placed grasp needs and keeps its own free."""
        near = [other for other in self.shapes if other.name not in ignore and
                math.hypot(pose[0] - other.x, pose[1] - other.y) < _model_shapes(model)[2] + other.radius
                + FOOTPRINT_GAP_M]  # bounding circles apart: no clash
        candidate = _table_shapes(name, model, pose)
        square = MODEL_ROLES.get(model) == "appliance"
        if any(math.hypot(cx, cy) < ROBOT_KEEP_OUT_M + r or
               (max(abs(cx), abs(cy)) + r > TABLE_HALF_M - FOOTPRINT_GAP_M if square
                else math.hypot(cx, cy) + r > TABLE_EDGE_M)
               for cx, cy, r in candidate.footprint):
            return False
        for other in near:
            if _overlap(candidate.footprint, other.footprint, FOOTPRINT_GAP_M) \
                    or _overlap(candidate.grasp_room, other.footprint, 0.0) \
                    or _overlap(other.grasp_room, candidate.footprint, 0.0):
                return False
        return True


def _on_burner(cookware: PlacedObject, burner: PlacedObject, rng: random.Random, table: _Table) -> PlacedObject | None:
    """Cookware centred on its burner, handle turned along the table's edge (either way) so the arm reaches it."""
    x, y, _, yaw = burner.pose
    if burner.role != "heater":  # a colander in its drain bowl: its rim grasp (-x) faces the robot, as the bowl's does
        turns = (0.0,)
    else:
        outward = math.copysign(math.pi / 2, yaw) if abs(yaw) > 1e-6 else rng.choice((math.pi / 2, -math.pi / 2))
        turns = (outward, -outward)
    for turn in turns:  # the handle away from the front first
        pose = (x, y, BURNER_SURFACE_M, yaw + turn)
        if table.fits(cookware.name, cookware.model_name, pose, ignore=(burner.name,)):
            return replace(cookware, pose=pose)
    return None


def _container_units(groups, trays: bool) -> list[tuple[_Piece | None, tuple[_Piece, ...]]]:
    """(tray or None, the containers it holds) for the ingredient groups: ``ingredient_k`` holds group k.

    Without ``trays`` each group has a small bowl of its own; with them, the groups of at most
    CUP_MAX_INGREDIENTS ingredients go into prep cups, in recipe order, a tray of len(TRAY_SLOTS) slots at a time,
    and the larger groups keep a small bowl."""
    bowls = [_Piece(f"ingredient_{k}", "small_bowl") for k, group in enumerate(groups, start=1)
             if not trays or len(group) > CUP_MAX_INGREDIENTS]
    cups = [_Piece(f"ingredient_{k}", "prep_cup") for k, group in enumerate(groups, start=1)
            if trays and len(group) <= CUP_MAX_INGREDIENTS]
    slots = len(TRAY_SLOTS)
    units: list[tuple[_Piece | None, tuple[_Piece, ...]]] = [
        (_Piece(f"tray_{n + 1}", "ingredient_tray"), tuple(cups[n * slots:(n + 1) * slots]))
        for n in range((len(cups) + slots - 1) // slots)]
    return units + [(None, (bowl,)) for bowl in bowls]


def _on_tray(tray: PlacedObject, cups, table: _Table) -> list[PlacedObject] | None:
    """The cups standing in the tray's slots, in order, or None when one of them is out of the reach ranges
    (PLACEMENT_RADIUS of a prep cup, OTHER_ANGLE_RAD) or its footprint or grasp room clashes with what is placed."""
    standing = [replace(cup, pose=slot_pose(tray.pose, k)) for k, cup in enumerate(cups)]
    low, high = PLACEMENT_RADIUS["prep_cup"]
    if all(low <= math.hypot(*cup.pose[:2]) <= high and abs(math.atan2(cup.pose[1], cup.pose[0])) <= OTHER_ANGLE_RAD
           and table.fits(cup.name, cup.model_name, cup.pose) for cup in standing):  # where a bowl of its own could
        return standing
    return None


def _arrange(pieces, groups, vocab, rng: random.Random, trays: bool = False,
             order: dict[str, int] = CROWDED_ORDERS[0]) -> list[PlacedObject] | str:
    """Greedy placement: each burner together with the cookware standing on it, then the other pieces,
    then the ingredient containers packed ring by ring; with ``trays`` (prep cups on ingredient trays, a
    crowded table) in ``order`` (one of CROWDED_ORDERS), everything packed ring by ring.  The name of the first
    piece that finds no place when one does not."""
    placed: list[PlacedObject] = []
    table = _Table()
    on_burner = {piece.on: piece for piece in pieces if piece.on is not None}
    contents = {f"ingredient_{k}": group for k, group in enumerate(groups, start=1)}
    units: list[tuple[_Piece, object]] = [(piece, on_burner.get(piece.name)) for piece in pieces if piece.on is None]
    for tray, held in _container_units(groups, trays):
        units.append((tray, held) if tray is not None else (held[0], None))
    if trays:  # a crowded table: the large round pieces first, then the containers, the thin tools last (in the gaps)
        units.sort(key=lambda unit: order[MODEL_ROLES[unit[0].model]])
    side = rng.choice((-1.0, 1.0))
    for piece, standing in units:
        obj = _placed(piece, vocab, contents=contents.get(piece.name, ()))
        limit = HEATER_ANGLE_RAD if obj.role == "heater" else \
            (APPLIANCE_ANGLE_RAD if obj.role == "appliance" else OTHER_ANGLE_RAD)
        packed = "sweep" if obj.role == "heater" else \
            ("rings" if trays or piece.name in contents else None)
        chosen = None
        poses = _candidates(obj, rng, limit, packed, side)
        if obj.role == "appliance":  # its opening turned aside: the arm loads it along the table, not from the base
            aside = APPLIANCE_TURNS_RAD.get(obj.model_name, APPLIANCE_TURN_RAD)
            poses = [(x, y, z, yaw + turn) for x, y, z, yaw in poses for turn in (aside, -aside)]
        for pose in poses:
            if not table.fits(obj.name, obj.model_name, pose):
                continue
            candidate = replace(obj, pose=pose)
            if standing is None:
                chosen = (candidate,)
                break
            if obj.role == "tray":
                cups = _on_tray(candidate, [_placed(cup, vocab, contents=contents[cup.name]) for cup in standing],
                                table)
                if cups is not None:
                    chosen = (candidate, *cups)
                    break
                continue
            cookware = _on_burner(_placed(standing, vocab), candidate, rng, table)
            if cookware is not None:
                chosen = (candidate, cookware)
                break
        if chosen is None:
            return piece.name
        placed.extend(chosen)
        for item in chosen:
            table.add(item)
    return placed


def layout_needs(analysis: RecipeAnalysis, layout: Layout) -> tuple[tuple[int, str, str], ...]:
    """(step, operation, what is missing) for each task the given layout cannot serve but the composed kitchen can."""
    groups = ingredient_groups(analysis)
    ideal, _ = _resolve(_virtual_layout(VIRTUAL_PIECES, groups), analysis)
    given, _ = _resolve(layout, analysis)
    lacking = []
    for want, have in zip(ideal, given):
        if want.executable and not have.executable:
            lacking.append((have.step, have.operation, have.reason))
    return tuple(lacking)

