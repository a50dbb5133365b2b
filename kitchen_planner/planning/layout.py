"""Kitchen layouts: Drake model directives (``*.dmd.yaml``) read into :class:`Layout` values.

Drake-free.  A layout file is a Drake model-directives file restricted to what a kitchen needs,
so it loads unchanged with ``LoadModelDirectives`` and is also read here (with line numbers, for
clear errors) into frozen values:

.. code-block:: yaml

    # vocab: spare_bowl = U:小鉢        (optional: which vocab headword an instance realises)
    directives:
    - add_model: {name: vp6242, file: package://kitchen_planner/vp6242.sdf}
    - add_weld: {parent: world, child: vp6242::base_link}
    - add_model: {name: gripper, file: package://kitchen_planner/gripper.sdf}
    - add_weld: {parent: vp6242::link6, child: gripper::body}
    - add_model: {name: hot_plate, file: package://kitchen_planner/hot_plate.sdf}
    - add_weld:
        parent: world
        child: hot_plate::body
        X_PC: {translation: [0.30, 0.0, 0.0], rotation: !Rpy {deg: [0, 0, 0]}}

Rules: only ``add_model`` (keys ``name``, ``file``) and ``add_weld`` (``parent``, ``child``,
``X_PC`` with ``translation`` and an upright ``!Rpy`` rotation) directives; models are this
package's (``package://kitchen_planner/<model>.sdf``); every object is welded to the world by its
``body`` link exactly once; the robot's ``base_link`` is at the world origin and the gripper is
welded to ``vp6242::link6``; one robot, one gripper, one table.

Which vocabulary headword an instance realises comes from the ``model`` column of vocab/E.tsv,
U.tsv and T.tsv (the first row naming that model; every row naming it is an alias), except that
small bowls (``small_bowl.sdf``) are ingredient bowls with no headword.  A comment line
``# vocab: NAME = TYPE:WORD`` (or ``= none``) overrides this for instance NAME.

Error codes (SceneError, E5xx), each naming the file, line and object:

    E501 layout file missing or unreadable      E502 YAML syntax error
    E503 unknown key or unsupported directive   E504 model file missing / not a package URL
    E505 unknown model or model instance        E506 duplicate instance name
    E507 bad pose (not numbers, not upright)    E508 missing or misplaced weld / required object
    E509 bad ``# vocab:`` or ``# contents:`` comment  (E510..E519 are raised by scene.validate_layout)

A comment line ``# contents: NAME = FOOD, FOOD`` says what ingredient container NAME holds when
cooking starts (the mise-en-place of ``kitchen-planner layout``).
"""

from __future__ import annotations

import math
import pathlib
import random
import re
from dataclasses import dataclass, replace

import yaml

from kitchen_planner.analysis.vocabulary import load_tables
from kitchen_planner.errors import SceneError, printable
from kitchen_planner.paths import SDF_DIR
from kitchen_planner.types import CodeType

PACKAGE_NAME = "kitchen_planner"
PACKAGE_PREFIX = f"package://{PACKAGE_NAME}/"

MODELS_DIR = SDF_DIR

ROBOT_NAME = "vp6242"
GRIPPER_NAME = "gripper"
ROBOT_MODEL = "vp6242"
GRIPPER_MODEL = "gripper"

# Role of each known model (by the file's stem).  small_bowl is an ingredient bowl unless a
# ``# vocab:`` comment makes it a vocabulary container (then "cookware").
MODEL_ROLES = {
    "vp6242": "robot",
    "table": "table",
    "hot_plate": "heater",
    "frying_pan": "cookware",
    "pot": "cookware",
    "mixing_bowl": "cookware",
    "bag_stand": "cookware",  # a food bag held open in its stand (U ポリ袋: vocab/planning/models.tsv)
    "small_bowl": "ingredient_bowl",
    "prep_cup": "ingredient_bowl",
    "ingredient_tray": "tray",
    "plate": "plate",
    "whisk": "tool",
    "ladle": "tool",
    "turner": "tool",
    "tongs": "tool",
    "rubber_spatula": "tool",
    "spoon": "tool",
    "paper_towel": "tool",  # folded kitchen paper the robot wipes a pan with (planning/wiping.py)
    "pot_lid": "lid",
    "pan_lid": "lid",
    "hot_plate_lid": "lid",  # rests on the griddle's lip (vocab/planning/lids.tsv)
    # where skimmed scum goes (planning/skimming.py): no vocabulary word, so no task puts food in it
    "discard_bowl": "discard",
    # side-handled containers (grasped from the side: they go into an appliance's front opening)
    "heatproof_dish": "cookware",
    "mug": "cookware",
    "ramekin": "cookware",
    "colander": "cookware",
    # the bowl a colander stands in to drain (planning/drain.py): the drained water goes into it, no task's food
    "drain_bowl": "discard",
    "baking_tray": "cookware",
    # an appliance the robot loads (planning/appliances.py): not a heater under cookware, not grasped
    "microwave": "appliance",
    "oven": "appliance",
}
ROOT_LINK = {"vp6242": "base_link"}  # every other model's root link is "body"

# Footprints on the table used by random_layout: circles (x, y, radius) in the model frame (m),
# enclosing each model's collision geometry seen from above (tools/generate_models.py dimensions; wall boxes' corners included).
FOOTPRINTS = {
    "hot_plate": ((-0.065, -0.055, 0.086), (-0.065, 0.055, 0.086), (0.065, -0.055, 0.086),
                  (0.065, 0.055, 0.086)),
    "frying_pan": ((0.0, 0.0, 0.10), (0.16, 0.0, 0.03), (0.22, 0.0, 0.03)),
    "pot": ((0.0, 0.0, 0.08), (0.13, 0.0, 0.03), (0.19, 0.0, 0.03)),
    "mixing_bowl": ((0.0, 0.0, 0.089),),
    "bag_stand": ((0.0, 0.0, 0.079),),
    "small_bowl": ((0.0, 0.0, 0.044),),
    "discard_bowl": ((0.0, 0.0, 0.069),),
    "prep_cup": ((0.0, 0.0, 0.038),),
    "plate": ((0.0, 0.0, 0.094),),
    "whisk": ((-0.09, 0.0, 0.03), (-0.03, 0.0, 0.03), (0.03, 0.0, 0.03), (0.09, 0.0, 0.03),
              (0.12, 0.0, 0.03)),
    "ladle": ((-0.09, 0.0, 0.03), (-0.03, 0.0, 0.03), (0.04, 0.0, 0.03), (0.115, 0.0, 0.036)),
    "turner": ((-0.09, 0.0, 0.03), (-0.03, 0.0, 0.03), (0.05, 0.0, 0.05), (0.09, 0.0, 0.05)),
    "tongs": ((-0.09, 0.0, 0.03), (-0.03, 0.0, 0.03), (0.03, 0.0, 0.03), (0.09, 0.0, 0.03)),
    "rubber_spatula": ((-0.09, 0.0, 0.03), (-0.03, 0.0, 0.03), (0.04, 0.0, 0.035), (0.08, 0.0, 0.035)),
    "spoon": ((-0.09, 0.0, 0.03), (-0.03, 0.0, 0.03), (0.03, 0.0, 0.03), (0.07, 0.0, 0.03)),
    "paper_towel": ((0.0, 0.0, 0.040),),
    "pot_lid": ((0.0, 0.0, 0.092),),
    "pan_lid": ((0.0, 0.0, 0.112),),
    "hot_plate_lid": ((0.0, 0.0, 0.130),),
    "heatproof_dish": ((0.0, 0.0, 0.079), (-0.095, 0.0, 0.025)),
    "mug": ((0.0, 0.0, 0.047), (-0.06, 0.0, 0.022)),
    "ramekin": ((0.0, 0.0, 0.044), (-0.058, 0.0, 0.022)),
    "colander": ((0.0, 0.0, 0.094),),
    "drain_bowl": ((0.0, 0.0, 0.114),),
    "baking_tray": ((-0.045, -0.035, 0.058), (-0.045, 0.035, 0.058), (0.045, -0.035, 0.058), (0.045, 0.035, 0.058),
                    (-0.107, 0.0, 0.025)),
    "microwave": ((-0.065, -0.085, 0.108), (-0.065, 0.085, 0.108), (0.065, -0.085, 0.108), (0.065, 0.085, 0.108)),
    "oven": ((-0.075, -0.075, 0.107), (-0.075, 0.075, 0.107), (0.075, -0.075, 0.107), (0.075, 0.075, 0.107)),
}

# The ingredient tray's slots (tools/generate_models.py ingredient_tray; its slot_k frames): the (x, y) of each slot
# in the tray's frame (m), in order, and the height of its top, where a prep cup's model frame stands (m).
TRAY_SLOT_COUNT, TRAY_PITCH_M, TRAY_DEPTH_M = 3, 0.08, 0.08
TRAY_SLOTS = tuple((0.0, (k - (TRAY_SLOT_COUNT - 1) / 2) * TRAY_PITCH_M) for k in range(TRAY_SLOT_COUNT))
TRAY_TOP_M = 0.010
#: The tray's footprint: one circle round each slot's square of the board (its cup stands inside it).
FOOTPRINTS["ingredient_tray"] = tuple((x, y, math.hypot(TRAY_DEPTH_M, TRAY_PITCH_M) / 2 + 0.001) for x, y in TRAY_SLOTS)


def slot_pose(tray_pose: tuple[float, float, float, float], slot: int) -> tuple[float, float, float, float]:
    """World pose (x, y, z m, yaw rad) of a cup standing in slot ``slot`` (0-based) of a tray at ``tray_pose``."""
    x, y, z, yaw = tray_pose
    sx, sy = TRAY_SLOTS[slot]
    c, s = math.cos(yaw), math.sin(yaw)
    return (x + c * sx - s * sy, y + s * sx + c * sy, z + TRAY_TOP_M, yaw)


# Room the gripper's fingers need round each grasp frame: a circle (x, y, radius) in the model
# frame (m) that no other object's footprint may enter (random_layout keeps them free).
GRASP_ZONES = {
    "frying_pan": (0.178, 0.0, 0.045),
    "pot": (0.1515, 0.0, 0.045),
    "mixing_bowl": (-0.082, 0.0, 0.045),
    "bag_stand": (-0.0725, 0.0, 0.045),
    "small_bowl": (-0.0375, 0.0, 0.045),
    "prep_cup": (-0.0325, 0.0, 0.045),
    "plate": (-0.087, 0.0, 0.045),
    "whisk": (-0.066, 0.0, 0.045),
    "ladle": (-0.066, 0.0, 0.045),
    "turner": (-0.066, 0.0, 0.045),
    "tongs": (-0.066, 0.0, 0.045),
    "rubber_spatula": (-0.066, 0.0, 0.045),
    "spoon": (-0.066, 0.0, 0.045),
    "paper_towel": (0.0, 0.0, 0.045),
    "pot_lid": (0.0, 0.0, 0.045),
    "pan_lid": (0.0, 0.0, 0.045),
    "hot_plate_lid": (0.0, 0.0, 0.045),
    # a side grasp: the room is behind the handle, where the fingers come from (along the model's -x)
    "heatproof_dish": (-0.13, 0.0, 0.045),
    "mug": (-0.095, 0.0, 0.045),
    "ramekin": (-0.093, 0.0, 0.045),
    "colander": (-0.087, 0.0, 0.045),
    "baking_tray": (-0.155, 0.0, 0.045),
}
#: Room the arm needs in front of an appliance it loads (planning/appliances.py): a circle (x, y, radius) in the
#: model frame (m) before its opening at -x, where the container waits and the gripper reaches in.
LOADING_ROOMS = {"microwave": (-0.19, 0.0, 0.07), "oven": (-0.21, 0.0, 0.07)}
#: The open fingers at a grasp (tools/generate_models.py gripper): each finger's axis lies this far (m) to either
#: side of the grasp frame along the direction the fingers close (the grasp frame's y axis), a capsule of
#: GRIPPER_FINGER_RADIUS_M.  Either finger keeps the planner's 10 mm margin plus its 2.5 mm allowance
#: (clearance.py) from any neighbour, so no footprint may come within FINGER_ROOM_M of either finger's axis.
GRIPPER_FINGER_OFFSET_M = 0.033
GRIPPER_FINGER_RADIUS_M = 0.008
FINGER_ROOM_M = GRIPPER_FINGER_RADIUS_M + 0.010 + 0.0025
#: The model axis (of the object's own frame) along which the fingers close at its grasp frame: across a container's
#: rim radially (``x``: rim_grasp_pose), across a handle or a knob (``y``).
GRASP_CLOSING_AXIS = {"mixing_bowl": "x", "bag_stand": "x", "small_bowl": "x", "prep_cup": "x", "plate": "x", "colander": "x"}


@dataclass(frozen=True)
class PlacedObject:
    """One model instance of a layout.

    ``pose`` is x, y, z (m) and yaw (rad) of the model frame in the world (robot base at the
    origin).  ``aliases`` lists every vocabulary headword the model realises (vocab_word first).
    ``line`` is the line of its ``add_model`` directive in the layout file (0 when generated).
    ``contents`` lists the prepared ingredients an ingredient container holds when cooking starts
    (a ``# contents: NAME = 玉ねぎ, にんじん`` comment; empty: the planner assigns them).
    """

    name: str
    model_url: str
    code_type: str | None
    vocab_word: str | None
    pose: tuple[float, float, float, float]
    role: str
    aliases: tuple[str, ...] = ()
    line: int = 0
    contents: tuple[str, ...] = ()

    @property
    def model_name(self) -> str:
        """The model file's stem, e.g. ``small_bowl``."""
        return self.model_url.rsplit("/", 1)[-1].removesuffix(".sdf")


@dataclass(frozen=True)
class Layout:
    """A kitchen: the robot, the table and the objects on it.  ``path`` names the source."""

    path: str
    objects: tuple[PlacedObject, ...]
    gripper_model_url: str = PACKAGE_PREFIX + "gripper.sdf"

    def object(self, name: str) -> PlacedObject:
        for placed in self.objects:
            if placed.name == name:
                return placed
        known = ", ".join(o.name for o in self.objects)
        raise SceneError(f"no object named {name!r} in the layout (it has: {known})",
                         path=self.path, code="E505")

    def find(self, vocab_word: str) -> PlacedObject | None:
        """The object realising a vocabulary headword (its own word first, then aliases)."""
        for placed in self.objects:
            if placed.vocab_word == vocab_word:
                return placed
        for placed in self.objects:
            if vocab_word in placed.aliases:
                return placed
        return None

    def with_poses(self, poses) -> "Layout":
        """A copy with some objects moved: ``poses`` maps name -> (x, y, z, yaw) (m, rad)."""
        names = {o.name for o in self.objects}
        for name in poses:
            if name not in names:
                self.object(name)  # raises the E505 naming the object
        return replace(self, objects=tuple(
            replace(o, pose=tuple(float(v) for v in poses[o.name])) if o.name in poses else o
            for o in self.objects))

    @property
    def robot(self) -> PlacedObject:
        return next(o for o in self.objects if o.role == "robot")


def models_dir() -> pathlib.Path:
    """models/sdf: the directory holding package.xml (package ``kitchen_planner``)."""
    return MODELS_DIR


def package_xml_path() -> pathlib.Path:
    return MODELS_DIR / "package.xml"


def default_layout_path() -> pathlib.Path:
    """models/sdf/layouts/default.dmd.yaml."""
    return MODELS_DIR / "layouts" / "default.dmd.yaml"


def model_file(model_url: str) -> pathlib.Path:
    """The file a ``package://kitchen_planner/...`` URL names."""
    return MODELS_DIR / model_url.removeprefix(PACKAGE_PREFIX)


def _is_model_file(model_url: str) -> bool:
    """Whether the URL names an existing file; a name the system cannot look up (too long, a NUL) names none."""
    try:
        return model_file(model_url).is_file()
    except (OSError, ValueError):
        return False


# --------------------------------------------------------------------------
# The vocabulary's model column


@dataclass(frozen=True)
class _VocabModelRow:
    code_type: str
    word: str
    model_url: str
    base_position: str
    stand_in: bool = False  # the model comes from vocab/planning/models.tsv (the row's own column names none)


def vocabulary_model_rows(vocab_dir: pathlib.Path | None = None) -> tuple[_VocabModelRow, ...]:
    """E/U/T rows that name a model, in file order (the database's rows-only load: no tokeniser)."""
    from kitchen_planner.planning.objects import planned_model  # the planning tables' models for rows naming none

    tables = load_tables(vocab_dir, (CodeType.E, CodeType.U, CodeType.T))
    rows = []
    for code_type in (CodeType.E, CodeType.U, CodeType.T):
        for entry in tables[code_type]:
            own = entry.attribute("model").strip()
            model = planned_model(code_type.value, entry.word, own)
            if model:
                rows.append(_VocabModelRow(code_type.value, entry.word, model, entry.attribute("base_position"),
                                           stand_in=model != own))
    return tuple(rows)


def _vocab_by_model() -> dict[str, list[_VocabModelRow]]:
    by_model: dict[str, list[_VocabModelRow]] = {}
    for row in vocabulary_model_rows():
        by_model.setdefault(row.model_url, []).append(row)
    return by_model


# --------------------------------------------------------------------------
# Reading a layout file


_SCALARS = yaml.constructor.SafeConstructor()


class _Node:
    """A YAML value with the line it started on (1-based)."""

    def __init__(self, value, line: int, tag: str | None = None):
        self.value = value
        self.line = line
        self.tag = tag


def _convert(node: yaml.Node) -> _Node:
    line = node.start_mark.line + 1
    tag = node.tag if node.tag and node.tag.startswith("!") and not node.tag.startswith("!!") else None
    if isinstance(node, yaml.MappingNode):
        mapping = {}
        for key_node, value_node in node.value:
            key = key_node.value if isinstance(key_node, yaml.ScalarNode) else str(key_node.value)
            if key in mapping:
                raise _LayoutSyntax(f"key {key!r} appears twice", key_node.start_mark.line + 1, "E503")
            mapping[key] = _convert(value_node)
        return _Node(mapping, line, tag)
    if isinstance(node, yaml.SequenceNode):
        return _Node([_convert(item) for item in node.value], line, tag)
    if tag is not None:  # a tagged scalar (e.g. "!Rpy 5") keeps its text; callers reject it
        return _Node(node.value, line, tag)
    try:
        return _Node(_SCALARS.construct_object(node, deep=True), line, tag)
    except (ValueError, OverflowError, yaml.YAMLError) as exc:  # e.g. 2024-13-45 is no date
        raise _LayoutSyntax(f"cannot read the value {node.value[:40]!r}: {exc}", line, "E502") from None


class _LayoutSyntax(Exception):
    def __init__(self, message: str, line: int, code: str):
        super().__init__(message)
        self.message, self.line, self.code = message, line, code


def _error(path: str, line: int, code: str, message: str) -> SceneError:
    return SceneError(message, path=path, line=line or None, code=code)


def _expect_keys(node: _Node, allowed: set[str], required: set[str], what: str, path: str) -> dict:
    if not isinstance(node.value, dict):
        raise _error(path, node.line, "E503", f"{what} must be a mapping")
    unknown = sorted(set(node.value) - allowed)
    if unknown:
        raise _error(path, node.value[unknown[0]].line, "E503",
                     f"unknown key {unknown[0]!r} in {what} (allowed: {', '.join(sorted(allowed))})")
    missing = sorted(required - set(node.value))
    if missing:
        raise _error(path, node.line, "E503", f"{what} is missing {missing[0]!r}")
    return node.value


def _numbers(node: _Node, count: int, what: str, path: str) -> tuple[float, ...]:
    values = node.value
    if (not isinstance(values, list) or len(values) != count
            or not all(isinstance(v.value, (int, float)) and not isinstance(v.value, bool) for v in values)):
        raise _error(path, node.line, "E507", f"{what} must be a list of {count} numbers")
    numbers = tuple(float(v.value) for v in values)
    if not all(math.isfinite(v) for v in numbers):
        raise _error(path, node.line, "E507", f"{what} must be finite")
    return numbers


def _parse_transform(node: _Node, who: str, path: str) -> tuple[float, float, float, float]:
    fields = _expect_keys(node, {"translation", "rotation"}, set(), f"X_PC of {who}", path)
    x, y, z = _numbers(fields["translation"], 3, f"translation of {who}", path) \
        if "translation" in fields else (0.0, 0.0, 0.0)
    yaw = 0.0
    if "rotation" in fields:
        rotation = fields["rotation"]
        if rotation.tag != "!Rpy":
            raise _error(path, rotation.line, "E507",
                         f"rotation of {who} must be written !Rpy {{deg: [0, 0, yaw]}} (got {rotation.tag or 'no tag'})")
        angles = _expect_keys(rotation, {"deg", "rad"}, set(), f"rotation of {who}", path)
        if len(angles) != 1:
            raise _error(path, rotation.line, "E507", f"rotation of {who} needs exactly one of deg or rad")
        unit, value = next(iter(angles.items()))
        roll, pitch, yaw = _numbers(value, 3, f"rotation of {who}", path)
        if unit == "deg":
            roll, pitch, yaw = (math.radians(v) for v in (roll, pitch, yaw))
        if abs(roll) > 1e-9 or abs(pitch) > 1e-9:
            raise _error(path, rotation.line, "E507",
                         f"{who} must stand upright on the table: only a yaw rotation is allowed "
                         f"(got roll {math.degrees(roll):.1f} deg, pitch {math.degrees(pitch):.1f} deg)")
    return (x, y, z, yaw)


_VOCAB_COMMENT = re.compile(r"^\s*#\s*vocab\s*:(.*)$")


def _parse_vocab_comments(text: str, path: str) -> dict[str, tuple[str | None, str | None, int]]:
    overrides = {}
    for number, line in enumerate(text.splitlines(), start=1):
        match = _VOCAB_COMMENT.match(line)
        if not match:
            continue
        body = match.group(1).strip()
        parts = [p.strip() for p in body.split("=")]
        if len(parts) != 2 or not parts[0]:
            raise _error(path, number, "E509", "a vocab comment reads '# vocab: NAME = TYPE:WORD' or '= none'")
        name, target = parts
        if target.lower() == "none":
            overrides[name] = (None, None, number)
            continue
        code_type, _, word = target.partition(":")
        if code_type not in ("E", "U", "T") or not word.strip():
            raise _error(path, number, "E509",
                         f"vocab mapping for {name!r} must be E:WORD, U:WORD, T:WORD or none (got {target!r})")
        overrides[name] = (code_type, word.strip(), number)
    return overrides


_CONTENTS_COMMENT = re.compile(r"^\s*#\s*contents\s*:(.*)$")


def _parse_contents_comments(text: str, path: str) -> dict[str, tuple[tuple[str, ...], int]]:
    """``# contents: NAME = FOOD, FOOD`` lines: NAME -> (foods, line)."""
    contents = {}
    for number, line in enumerate(text.splitlines(), start=1):
        match = _CONTENTS_COMMENT.match(line)
        if not match:
            continue
        name, sep, foods = (part.strip() for part in match.group(1).partition("="))
        items = tuple(f.strip() for f in foods.split(",") if f.strip())
        if not sep or not name or not items:
            raise _error(path, number, "E509", "a contents comment reads '# contents: NAME = FOOD, FOOD'")
        if name in contents:
            raise _error(path, number, "E509", f"contents of {name!r} given twice (first on line {contents[name][1]})")
        contents[name] = (items, number)
    return contents


def load_layout(path: str | pathlib.Path | None = None) -> Layout:
    """Read a ``*.dmd.yaml`` layout (None: the default one); SceneError E5xx on bad input."""
    layout_path = pathlib.Path(path) if path is not None else default_layout_path()
    shown = str(layout_path)
    try:
        text = layout_path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise _error(shown, 0, "E501", "layout file not found") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise _error(shown, 0, "E501", f"cannot read the layout file: {exc}") from None
    return parse_layout(text, shown)


def parse_layout(text: str, path: str = "<layout>") -> Layout:
    """Parse layout text (see the module docstring); ``path`` is used in messages."""
    from kitchen_planner.files import check_yaml_limits

    check_yaml_limits(text, path, SceneError, "E520")  # nesting, alias expansion, long numbers: before any work
    try:
        root_node = yaml.compose(text, Loader=yaml.SafeLoader)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        line = mark.line + 1 if mark is not None else 0
        problem = getattr(exc, "problem", None) or str(exc)
        raise _error(path, line, "E502", f"YAML syntax error: {problem}") from None
    if root_node is None:
        raise _error(path, 0, "E508", "the layout is empty: it needs a 'directives' list")
    try:
        root = _convert(root_node)
    except _LayoutSyntax as exc:
        raise _error(path, exc.line, exc.code, exc.message) from None
    top = _expect_keys(root, {"directives"}, {"directives"}, "the layout", path)
    directives = top["directives"]
    if not isinstance(directives.value, list):
        raise _error(path, directives.line, "E503", "'directives' must be a list")

    models: dict[str, tuple[str, int]] = {}  # name -> (url, line)
    welds: dict[str, tuple[str, tuple[float, float, float, float], int]] = {}
    for directive in directives.value:
        if not isinstance(directive.value, dict) or len(directive.value) != 1:
            raise _error(path, directive.line, "E503",
                         "each directive must be one 'add_model' or 'add_weld' mapping")
        kind, body = next(iter(directive.value.items()))
        if kind == "add_model":
            fields = _expect_keys(body, {"name", "file"}, {"name", "file"}, "add_model", path)
            name, url = str(fields["name"].value), str(fields["file"].value)
            if name in models:
                raise _error(path, fields["name"].line, "E506",
                             f"model instance {name!r} is declared twice (first on line {models[name][1]})")
            if not url.startswith(PACKAGE_PREFIX) or not url.endswith(".sdf"):
                raise _error(path, fields["file"].line, "E504",
                             f"model {name!r}: file must be a {PACKAGE_PREFIX}<model>.sdf URL (got {url!r})")
            stem = url.removeprefix(PACKAGE_PREFIX).removesuffix(".sdf")
            if not _is_model_file(url):
                raise _error(path, fields["file"].line, "E504",
                             f"model {name!r}: {printable(url[:200])} does not exist (looked for "
                             f"{printable(str(model_file(url))[:300])})")
            if stem not in MODEL_ROLES and stem != GRIPPER_MODEL:
                raise _error(path, fields["file"].line, "E505",
                             f"model {name!r}: unknown model {stem!r} (known: {', '.join(sorted(MODEL_ROLES))}, gripper)")
            models[name] = (url, fields["name"].line)
        elif kind == "add_weld":
            fields = _expect_keys(body, {"parent", "child", "X_PC"}, {"parent", "child"}, "add_weld", path)
            parent, child = str(fields["parent"].value), str(fields["child"].value)
            instance, _, link = child.partition("::")
            if instance not in models:
                raise _error(path, fields["child"].line, "E505",
                             f"add_weld child {child!r}: no model instance {instance!r} was added before it")
            stem = models[instance][0].removeprefix(PACKAGE_PREFIX).removesuffix(".sdf")
            expected_link = ROOT_LINK.get(stem, "body")
            if link != expected_link:
                raise _error(path, fields["child"].line, "E508",
                             f"object {instance!r} must be welded by its link '{instance}::{expected_link}' (got {child!r})")
            if instance in welds:
                raise _error(path, fields["child"].line, "E508", f"object {instance!r} is welded twice")
            pose = _parse_transform(fields["X_PC"], repr(instance), path) if "X_PC" in fields else (0.0, 0.0, 0.0, 0.0)
            welds[instance] = (parent, pose, fields["child"].line)
        else:
            raise _error(path, directive.line, "E503",
                         f"unsupported directive {kind!r}: layouts use only add_model and add_weld")

    overrides = _parse_vocab_comments(text, path)
    return _assemble(path, models, welds, overrides, _parse_contents_comments(text, path))


def _assemble(path, models, welds, overrides, contents=None) -> Layout:
    contents = contents or {}
    for name, (_, line) in contents.items():
        if name not in models:
            raise _error(path, line, "E509", f"contents comment names {name!r}, which the layout does not add")
    by_model = _vocab_by_model()
    for name, (_, _, line) in overrides.items():
        if name not in models:
            raise _error(path, line, "E509", f"vocab comment names {name!r}, which the layout does not add")
    objects = []
    stems = {name: url.removeprefix(PACKAGE_PREFIX).removesuffix(".sdf") for name, (url, _) in models.items()}
    if list(stems.values()).count(ROBOT_MODEL) != 1 or stems.get(ROBOT_NAME) != ROBOT_MODEL:
        raise _error(path, 0, "E508", f"a layout needs exactly one robot, named {ROBOT_NAME!r} "
                                      f"({PACKAGE_PREFIX}vp6242.sdf)")
    if list(stems.values()).count(GRIPPER_MODEL) != 1 or stems.get(GRIPPER_NAME) != GRIPPER_MODEL:
        raise _error(path, 0, "E508", f"a layout needs exactly one gripper, named {GRIPPER_NAME!r} "
                                      f"({PACKAGE_PREFIX}gripper.sdf)")
    if list(stems.values()).count("table") != 1:
        raise _error(path, 0, "E508", "a layout needs exactly one table (package://kitchen_planner/table.sdf)")
    gripper_url = ""
    for name, (url, line) in models.items():
        stem = stems[name]
        if name not in welds:
            raise _error(path, line, "E508", f"object {name!r} is added but never welded (add an add_weld for "
                                             f"'{name}::{ROOT_LINK.get(stem, 'body')}')")
        parent, pose, weld_line = welds[name]
        if stem == GRIPPER_MODEL:
            if parent != f"{ROBOT_NAME}::link6" or any(abs(v) > 1e-9 for v in pose):
                raise _error(path, weld_line, "E508",
                             f"the gripper must be welded to '{ROBOT_NAME}::link6' with no offset")
            gripper_url = url
            continue
        if parent != "world":
            raise _error(path, weld_line, "E508", f"object {name!r} must be welded to 'world' (got {parent!r})")
        if stem == ROBOT_MODEL and any(abs(v) > 1e-9 for v in pose):
            raise _error(path, weld_line, "E507", "the robot's base_link must be at the world origin (no X_PC)")
        role = MODEL_ROLES[stem]
        rows = by_model.get(url, [])
        code_type = rows[0].code_type if rows and role != "ingredient_bowl" else None
        vocab_word = rows[0].word if rows and role != "ingredient_bowl" else None
        aliases = tuple(r.word for r in rows) if vocab_word else ()
        if name in overrides:
            code_type, vocab_word, _ = overrides[name]
            aliases = (vocab_word,) if vocab_word else ()
            if role == "ingredient_bowl" and vocab_word:
                role = "cookware"
        if role in ("robot", "table"):
            code_type, vocab_word, aliases = None, None, ()
        held_foods = ()
        if name in contents:
            held_foods, contents_line = contents[name]
            if role != "ingredient_bowl":
                raise _error(path, contents_line, "E509",
                             f"contents comment names {name!r}, which is not an ingredient container ({role})")
        objects.append(PlacedObject(name=name, model_url=url, code_type=code_type, vocab_word=vocab_word,
                                    pose=pose, role=role, aliases=aliases, line=line, contents=held_foods))
    return Layout(path=path, objects=tuple(objects), gripper_model_url=gripper_url)


# --------------------------------------------------------------------------
# Writing layouts and making random ones


def layout_to_yaml(layout: Layout, header: str = "") -> str:
    """The model-directives text of a layout (loads with Drake's LoadModelDirectives)."""
    lines = [f"# {line}" if line else "#" for line in header.splitlines()]
    by_model = _vocab_by_model()
    for placed in layout.objects:
        rows = by_model.get(placed.model_url, [])
        default_word = rows[0].word if rows and placed.role != "ingredient_bowl" else None
        if placed.role not in ("robot", "table") and placed.vocab_word != default_word:
            target = f"{placed.code_type}:{placed.vocab_word}" if placed.vocab_word else "none"
            lines.append(f"# vocab: {placed.name} = {target}")
    for placed in layout.objects:
        if placed.contents:
            lines.append(f"# contents: {placed.name} = {', '.join(placed.contents)}")
    lines.append("directives:")
    for placed in layout.objects:
        link = ROOT_LINK.get(placed.model_name, "body")
        lines.append(f"- add_model: {{name: {placed.name}, file: {placed.model_url}}}")
        if placed.role == "robot":
            lines.append(f"- add_weld: {{parent: world, child: {placed.name}::{link}}}")
            lines.append(f"- add_model: {{name: {GRIPPER_NAME}, file: {layout.gripper_model_url}}}")
            lines.append(f"- add_weld: {{parent: {placed.name}::link6, child: {GRIPPER_NAME}::body}}")
            continue
        x, y, z, yaw = placed.pose
        lines += ["- add_weld:", "    parent: world", f"    child: {placed.name}::{link}",
                  "    X_PC:", f"      translation: [{x:.4f}, {y:.4f}, {z:.4f}]",
                  f"      rotation: !Rpy {{deg: [0, 0, {math.degrees(yaw):.2f}]}}"]
    return "\n".join(lines) + "\n"


def footprint_circles_at(model: str, pose) -> list[tuple[float, float, float]]:
    """Model ``model``'s footprint circles (x, y, radius; world, m) at ``pose`` (x, y, z, yaw)."""
    x, y, _, yaw = pose
    c, s = math.cos(yaw), math.sin(yaw)
    return [(x + c * cx - s * cy, y + s * cx + c * cy, r) for cx, cy, r in FOOTPRINTS.get(model, ())]


def _grasp_zone_in_model(model: str) -> tuple[tuple[float, float, float], ...]:
    if model in LOADING_ROOMS:
        return (LOADING_ROOMS[model],)
    if model not in GRASP_ZONES:
        return ()
    zx, zy, r = GRASP_ZONES[model]
    circles = [(zx, zy, r)]
    dx, dy = (1.0, 0.0) if GRASP_CLOSING_AXIS.get(model, "y") == "x" else (0.0, 1.0)
    for side in (-1.0, 1.0):
        circles.append((zx + side * GRIPPER_FINGER_OFFSET_M * dx, zy + side * GRIPPER_FINGER_OFFSET_M * dy,
                        FINGER_ROOM_M))
    return tuple(circles)


def grasp_zone_at(model: str, pose) -> list[tuple[float, float, float]]:
    """Circles (x, y, radius; world, m) no other footprint may enter round the grasp of model ``model`` at ``pose``:
    the room round the grasp frame (GRASP_ZONES) and round each open finger's axis (FINGER_ROOM_M)."""
    x, y, _, yaw = pose
    c, s = math.cos(yaw), math.sin(yaw)
    return [(x + c * cx - s * cy, y + s * cx + c * cy, r) for cx, cy, r in _grasp_zone_in_model(model)]


def _footprint_circles(placed: PlacedObject) -> list[tuple[float, float, float]]:
    return footprint_circles_at(placed.model_name, placed.pose)


def _grasp_zone(placed: PlacedObject) -> list[tuple[float, float, float]]:
    return grasp_zone_at(placed.model_name, placed.pose)


def _circles_overlap(first, second, margin: float) -> bool:
    return any(math.hypot(xa - xb, ya - yb) < ra + rb + margin for xa, ya, ra in first for xb, yb, rb in second)


def footprints_overlap(a: PlacedObject, b: PlacedObject, margin: float = 0.0) -> bool:
    """Whether two objects' table footprints (circle sets) come closer than ``margin`` (m)."""
    return _circles_overlap(_footprint_circles(a), _footprint_circles(b), margin)


def blocks_grasp(a: PlacedObject, b: PlacedObject) -> bool:
    """Whether either object's footprint enters the room the gripper needs at the other's grasp."""
    return (_circles_overlap(_grasp_zone(a), _footprint_circles(b), 0.0)
            or _circles_overlap(_grasp_zone(b), _footprint_circles(a), 0.0))


# Where random_layout may put things (m, rad): polar coordinates of each model's reference point
# (its origin; for tools the handle/head junction), and the robot's keep-out radius.
_RANDOM_RADIUS = {"hot_plate": (0.29, 0.32), "mixing_bowl": (0.22, 0.34), "plate": (0.22, 0.34),
                  "small_bowl": (0.19, 0.38), "whisk": (0.25, 0.32), "ladle": (0.25, 0.32),
                  "turner": (0.25, 0.32)}
_ROBOT_KEEP_OUT = 0.11  # no footprint closer than this to the base axis (m)
_REACH_ANGLE = math.radians(150)  # |angle| of any placed object's reference point (J1 is +-160 deg)


_PLACEMENT_ORDER = ("heater", "cookware", "plate", "tool", "ingredient_bowl")


def random_layout(seed: int, restarts: int = 500, attempts: int = 200) -> Layout:
    """A random layout of the default layout's objects, deterministic per seed.

    The hot plate stays in front (within +-35 deg), everything else goes anywhere round the
    robot within +-150 deg of the front, at distances the arm reaches, with containers turned so
    that their grasp side faces the robot and tools lying radially, handle inwards.  Footprints
    keep 0.02 m apart and out of each other's grasp zones (GRASP_ZONES).  Objects are placed largest first; when one finds no place the whole
    layout starts again.  scene.validate_layout accepts the result (tests check this over seeds).
    """
    base = load_layout(default_layout_path())
    rng = random.Random(seed)
    fixed = [replace(o, line=0) for o in base.objects if o.role in ("robot", "table")]
    movable = sorted((o for o in base.objects if o.role not in ("robot", "table")),
                     key=lambda o: _PLACEMENT_ORDER.index(o.role) if o.role in _PLACEMENT_ORDER else 99)
    for _ in range(restarts):
        placed = _try_place(movable, rng, attempts)
        if placed is not None:
            by_name = {o.name: o for o in fixed + placed}
            return Layout(path=f"random:{seed}", objects=tuple(by_name[o.name] for o in base.objects),
                          gripper_model_url=base.gripper_model_url)
    raise SceneError(f"random_layout({seed}): no free arrangement found", path=f"random:{seed}", code="E510")


def _try_place(movable, rng: random.Random, attempts: int) -> list[PlacedObject] | None:
    placed: list[PlacedObject] = []
    for obj in movable:
        low, high = _RANDOM_RADIUS[obj.model_name]
        limit = math.radians(35) if obj.role == "heater" else _REACH_ANGLE
        for _ in range(attempts):
            angle = rng.uniform(-limit, limit)
            radius = rng.uniform(low, high)
            candidate = replace(obj, pose=(radius * math.cos(angle), radius * math.sin(angle), 0.0, angle), line=0)
            circles = _footprint_circles(candidate)
            if any(math.hypot(cx, cy) < _ROBOT_KEEP_OUT + r for cx, cy, r in circles):
                continue
            if any(math.hypot(cx, cy) + r > 0.48 for cx, cy, r in circles):
                continue  # stay on the table (it is 1 m square round the robot)
            if any(footprints_overlap(candidate, other, margin=0.02) or blocks_grasp(candidate, other)
                   for other in placed):
                continue
            placed.append(candidate)
            break
        else:
            return None
    return placed
