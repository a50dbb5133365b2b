"""Write the SDFormat models in models/sdf/ from the dimensions below.

The committed ``models/sdf/*.sdf`` files are the output of this script; edit the
dimensions here and run ``python3 tools/generate_models.py`` to rewrite them (the
result is deterministic, so an unchanged run leaves ``git diff`` empty).

Conventions shared by every model (the motion library relies on them):

* Lengths in metres, angles in radians.  Each object model has one link, ``body``,
  whose frame is the model frame: origin on the table-top contact point (bottom
  centre), z up.  Layouts weld ``<model>::body`` to the world.
* Collision geometry is boxes, spheres and capsules only (SceneGraph's signed
  distance supports every pair of them; capsules keep the optimiser smooth).
  Containers are a bottom plate and a ring of wall boxes, so a tool can go inside
  the rim.  Visual geometry repeats the collision shapes (with a colour per model).
* Named frames: ``grasp`` (where the gripper's ``tcp`` goes to hold the object;
  its z axis is the approach direction, i.e. points down for a top grasp, and its
  y axis is the direction in which the fingers close), ``centre`` (the inner floor's
  centre inside a container, where food rests / centre of a cooking surface), ``rim`` (centre of the rim
  plane), ``spout`` (the pouring lip, on the rim, its x axis pointing outwards),
  ``handle`` (on a handle's axis, x along the handle pointing away from the
  object) and ``tip`` (a tool's working end, x along the tool pointing outwards).
"""

from __future__ import annotations

import math
import pathlib
from dataclasses import dataclass, field

MODELS_DIR = pathlib.Path(__file__).resolve().parents[1] / "models" / "sdf"

# Joint speed and acceleration defaults (rad/s, rad/s^2): conservative, the real
# controller's limits are not published (spec/robot.md).
VELOCITY_LIMIT = 1.0
ACCELERATION_LIMIT = 2.0

PI = math.pi

# Objects' collision geometry starts this far above their model frame's z = 0 (m), so that an
# object standing on the table (or a tool the gripper has just picked up) keeps a margin larger
# than the planner's collision padding plus its IK position tolerance.
CLEARANCE = 0.004


def fmt(value: float) -> str:
    text = f"{value:.6f}".rstrip("0").rstrip(".")
    return "0" if text in ("-0", "") else text


def pose_text(x=0.0, y=0.0, z=0.0, roll=0.0, pitch=0.0, yaw=0.0) -> str:
    """SDFormat pose text; angles are given in rad and written in degrees (``degrees="true"``)."""
    return " ".join([fmt(v) for v in (x, y, z)] + [fmt(math.degrees(v)) for v in (roll, pitch, yaw)])


POSE = '<pose degrees="true"'  # every pose element: x y z (m) roll pitch yaw (deg)


@dataclass
class Shape:
    kind: str  # box, sphere, capsule, cylinder (visual only)
    dims: tuple[float, ...]
    pose: tuple[float, ...] = (0, 0, 0, 0, 0, 0)
    collide: bool = True

    def geometry_xml(self) -> str:
        if self.kind == "box":
            return f"<box><size>{' '.join(fmt(v) for v in self.dims)}</size></box>"
        if self.kind == "sphere":
            return f"<sphere><radius>{fmt(self.dims[0])}</radius></sphere>"
        if self.kind == "capsule":
            return (f"<capsule><radius>{fmt(self.dims[0])}</radius>"
                    f"<length>{fmt(self.dims[1])}</length></capsule>")
        if self.kind == "cylinder":
            return (f"<cylinder><radius>{fmt(self.dims[0])}</radius>"
                    f"<length>{fmt(self.dims[1])}</length></cylinder>")
        raise ValueError(self.kind)


def capsule_between(p0, p1, radius, collide=True) -> Shape:
    """A capsule whose segment (end-cap centres) runs from p0 to p1 (m)."""
    dx, dy, dz = (b - a for a, b in zip(p0, p1))
    length = math.sqrt(dx * dx + dy * dy + dz * dz)
    centre = tuple((a + b) / 2 for a, b in zip(p0, p1))
    # Rotate +z onto the segment: pitch about y, then yaw about z (extrinsic roll-pitch-yaw).
    pitch = math.atan2(math.hypot(dx, dy), dz)
    yaw = math.atan2(dy, dx) if math.hypot(dx, dy) > 1e-12 else 0.0
    return Shape("capsule", (radius, length), (*centre, 0.0, pitch, yaw), collide)


@dataclass
class Link:
    name: str
    shapes: list[Shape]
    colour: tuple[float, float, float, float]
    mass: float = 0.2
    pose: tuple[float, ...] | None = None  # relative to the model frame
    pose_relative_to: str | None = None

    def xml(self, indent="    ") -> str:
        i2 = indent + "  "
        lines = [f'{indent}<link name="{self.name}">']
        if self.pose is not None:
            rel = f' relative_to="{self.pose_relative_to}"' if self.pose_relative_to else ""
            lines.append(f"{i2}{POSE}{rel}>{pose_text(*self.pose)}</pose>")
        inertia = max(self.mass * 0.003, 1e-5)
        lines += [f"{i2}<inertial>",
                  f"{i2}  <mass>{fmt(self.mass)}</mass>",
                  f"{i2}  <inertia><ixx>{fmt(inertia)}</ixx><iyy>{fmt(inertia)}</iyy>"
                  f"<izz>{fmt(inertia)}</izz><ixy>0</ixy><ixz>0</ixz><iyz>0</iyz></inertia>",
                  f"{i2}</inertial>"]
        r, g, b, a = self.colour
        colour = f"{fmt(r)} {fmt(g)} {fmt(b)} {fmt(a)}"
        for n, shape in enumerate(self.shapes):
            lines += [f'{i2}<visual name="visual_{n}">',
                      f"{i2}  {POSE}>{pose_text(*shape.pose)}</pose>",
                      f"{i2}  <geometry>{shape.geometry_xml()}</geometry>",
                      f"{i2}  <material><diffuse>{colour}</diffuse></material>",
                      f"{i2}</visual>"]
        for n, shape in enumerate(s for s in self.shapes if s.collide):
            lines += [f'{i2}<collision name="collision_{n}">',
                      f"{i2}  {POSE}>{pose_text(*shape.pose)}</pose>",
                      f"{i2}  <geometry>{shape.geometry_xml()}</geometry>",
                      f"{i2}</collision>"]
        lines.append(f"{indent}</link>")
        return "\n".join(lines)


@dataclass
class Model:
    name: str
    description: str
    links: list[Link]
    joints: list[str] = field(default_factory=list)
    frames: dict[str, tuple[str, tuple[float, ...]]] = field(default_factory=dict)

    def xml(self) -> str:
        lines = ['<?xml version="1.0"?>',
                 "<!-- Generated by tools/generate_models.py: edit the dimensions there. -->",
                 f"<!-- {self.description} -->",
                 '<sdf version="1.9" xmlns:drake="http://drake.mit.edu">',
                 f'  <model name="{self.name}">']
        lines += [link.xml() for link in self.links]
        lines += self.joints
        for frame_name, (attached_to, pose) in self.frames.items():
            lines += [f'    <frame name="{frame_name}" attached_to="{attached_to}">',
                      f'      {POSE} relative_to="{attached_to}">{pose_text(*pose)}</pose>',
                      "    </frame>"]
        lines += ["  </model>", "</sdf>", ""]
        return "\n".join(lines)


# --------------------------------------------------------------------------
# Containers: a bottom and a ring of wall boxes


def container_shapes(outer_radius, height, wall=0.006, bottom=0.006, segments=10,
                     bottom_radius=None) -> list[Shape]:
    """Bottom plate plus ``segments`` vertical wall boxes on a circle (m)."""
    shapes = []
    bottom_radius = bottom_radius if bottom_radius is not None else outer_radius
    side = 2 * bottom_radius * math.cos(PI / 8)  # two crossed squares ~ an octagon
    for angle in (0.0, PI / 4):
        shapes.append(Shape("box", (side * 0.77, side * 0.77, bottom),
                            (0, 0, CLEARANCE + bottom / 2, 0, 0, angle)))
    mid_radius = outer_radius - wall / 2
    width = 2 * outer_radius * math.tan(PI / segments)
    for k in range(segments):
        angle = 2 * PI * k / segments
        shapes.append(Shape("box", (wall, width, height - bottom - CLEARANCE),
                            (mid_radius * math.cos(angle), mid_radius * math.sin(angle),
                             CLEARANCE + bottom + (height - bottom - CLEARANCE) / 2, 0, 0, angle)))
    return shapes


def rim_grasp_pose(radius, height, wall, depth=0.02):
    """Top grasp on the rim at the container's -x side; fingers close radially (along x)."""
    # tcp z down (-z), tcp y along +x (radial), tcp x = y cross z = (0, 1, 0): yaw 90 deg then roll 180.
    return (-(radius - wall / 2), 0.0, height - depth, PI, 0.0, PI / 2)


def bowl_frames(radius, height, wall, bottom, grasp_depth=0.02):
    """A bowl's named frames: centre on its inner floor, rim and spout (+x) at its top, the rim grasp at -x."""
    return {"centre": ("body", (0, 0, CLEARANCE + bottom, 0, 0, 0)),  # the inner floor
            "rim": ("body", (0, 0, height, 0, 0, 0)),
            "spout": ("body", (radius, 0, height, 0, 0, 0)),
            "grasp": ("body", rim_grasp_pose(radius, height, wall, depth=grasp_depth))}


STEEL = (0.72, 0.74, 0.78, 1.0)
DARK = (0.15, 0.15, 0.17, 1.0)


def mixing_bowl() -> Model:
    radius, height, wall, bottom = 0.085, 0.075, 0.006, 0.006
    return Model(
        "mixing_bowl", "Mixing bowl (U ボウル): 0.17 m wide, 0.075 m deep.",
        [Link("body", container_shapes(radius, height, wall, bottom=bottom, segments=12, bottom_radius=0.06),
              (0.20, 0.55, 0.95, 1.0), mass=0.3)],
        frames=bowl_frames(radius, height, wall, bottom))


def bag_stand() -> Model:
    """A food bag held open in its stand (U ポリ袋, 保存袋): the stand's ring keeps the bag's mouth open and round, so
    the robot treats it as a deep narrow bowl: food is put in over its rim, worked in it with a tool and poured out
    over its mouth (the spout frame at +x), grasped on the stand's ring at -x.  Closing the bag (口を閉じる) and
    massaging it from outside stay a person's."""
    radius, height, wall, bottom = 0.075, 0.085, 0.005, 0.005
    return Model(
        "bag_stand", "Food bag in its stand (U ポリ袋): 0.15 m wide, 0.085 m deep, held open by the stand's ring.",
        [Link("body", container_shapes(radius, height, wall, bottom=bottom, segments=10),
              (0.92, 0.94, 0.96, 1.0), mass=0.15)],
        frames=bowl_frames(radius, height, wall, bottom))


def small_bowl() -> Model:
    radius, height, wall, bottom = 0.04, 0.045, 0.005, 0.005
    return Model(
        "small_bowl", "Small ingredient bowl (U 小鉢): 0.08 m wide, 0.045 m deep.",
        [Link("body", container_shapes(radius, height, wall, segments=8, bottom=bottom),
              (0.95, 0.85, 0.10, 1.0), mass=0.1)],
        frames=bowl_frames(radius, height, wall, bottom, grasp_depth=0.015))


def discard_bowl() -> Model:
    """The bowl skimmed scum (アク) is emptied into: a wide, shallow bowl the ladle's cup pours into from above."""
    radius, height, wall, bottom = 0.065, 0.05, 0.005, 0.005
    return Model(
        "discard_bowl", "Discard bowl for skimmed scum (アク): 0.13 m wide, 0.05 m deep; no vocabulary word, so "
        "no recipe task puts food in it.",
        [Link("body", container_shapes(radius, height, wall, segments=10, bottom=bottom),
              (0.55, 0.55, 0.55, 1.0), mass=0.15)],
        frames=bowl_frames(radius, height, wall, bottom, grasp_depth=0.015))


#: The prep cup (m): narrower than the small bowl, for one or two prepared ingredients on an ingredient tray.
PREP_CUP_RADIUS, PREP_CUP_HEIGHT, PREP_CUP_WALL = 0.035, 0.045, 0.005


def prep_cup() -> Model:
    radius, height, wall = PREP_CUP_RADIUS, PREP_CUP_HEIGHT, PREP_CUP_WALL
    bottom = 0.005
    return Model(
        "prep_cup", "Prep cup for one prepared ingredient (stands in an ingredient tray's slot): 0.07 m wide, "
        "0.045 m deep.",
        [Link("body", container_shapes(radius, height, wall, segments=8, bottom=bottom),
              (0.98, 0.70, 0.20, 1.0), mass=0.08)],
        frames=bowl_frames(radius, height, wall, bottom, grasp_depth=0.015))


#: The ingredient tray (m): a flat board whose slots hold prep cups in one row along its y axis (its x axis
#: points away from the robot, so every cup's grasp side, its -x, faces the robot).
TRAY_SLOTS, TRAY_PITCH, TRAY_DEPTH, TRAY_THICKNESS = 3, 0.08, 0.08, 0.006


def tray_slot_y(k: int) -> float:
    """y (m) of slot ``k`` (1-based) on the ingredient tray."""
    return (k - (TRAY_SLOTS + 1) / 2) * TRAY_PITCH


def ingredient_tray() -> Model:
    length = TRAY_SLOTS * TRAY_PITCH
    top = CLEARANCE + TRAY_THICKNESS
    shapes = [Shape("box", (TRAY_DEPTH, length, TRAY_THICKNESS), (0, 0, CLEARANCE + TRAY_THICKNESS / 2, 0, 0, 0))]
    return Model(
        "ingredient_tray", f"Ingredient tray: a {TRAY_DEPTH:.2f} x {length:.2f} m board whose {TRAY_SLOTS} slots "
        "(frames slot_1..) hold prep cups in a row; the cups are objects of their own, standing on its top.",
        [Link("body", shapes, (0.45, 0.30, 0.18, 1.0), mass=0.4)],
        frames={"centre": ("body", (0, 0, top, 0, 0, 0)),
                **{f"slot_{k}": ("body", (0, tray_slot_y(k), top, 0, 0, 0)) for k in range(1, TRAY_SLOTS + 1)}})


def plate() -> Model:
    radius, thickness, lip = 0.09, 0.008, 0.016
    shapes = []
    for angle in (0.0, PI / 4):
        side = 2 * radius * 0.72
        shapes.append(Shape("box", (side, side, thickness), (0, 0, CLEARANCE + thickness / 2, 0, 0, angle)))
    segments, wall = 12, 0.006
    width = 2 * radius * math.tan(PI / segments)
    for k in range(segments):
        angle = 2 * PI * k / segments
        shapes.append(Shape("box", (wall, width, lip - CLEARANCE),
                            ((radius - wall / 2) * math.cos(angle), (radius - wall / 2) * math.sin(angle),
                             CLEARANCE + (lip - CLEARANCE) / 2, 0, 0, angle)))
    return Model(
        "plate", "Serving plate (U 皿): 0.18 m wide, flat with a 0.016 m lip.",
        [Link("body", shapes, (0.95, 0.95, 0.92, 1.0), mass=0.3)],
        frames={"centre": ("body", (0, 0, CLEARANCE + thickness, 0, 0, 0)),  # its flat top, where food lies
                "rim": ("body", (0, 0, lip, 0, 0, 0)),
                "grasp": ("body", rim_grasp_pose(radius, lip + 0.01, wall, depth=0.01))})


def hot_plate() -> Model:
    length, width, height = 0.26, 0.22, 0.035
    lip = 0.012
    shapes = [Shape("box", (length, width, height), (0, 0, height / 2, 0, 0, 0))]
    # A low lip round the griddle (so that a poured batter has a rim to aim at).
    for sign in (-1, 1):
        shapes.append(Shape("box", (length, 0.008, lip), (0, sign * (width / 2 - 0.004), height + lip / 2, 0, 0, 0)))
        shapes.append(Shape("box", (0.008, width, lip), (sign * (length / 2 - 0.004), 0, height + lip / 2, 0, 0, 0)))
    return Model(
        "hot_plate", "Electric hot plate / griddle (E ホットプレート): 0.26 x 0.22 m, surface 0.035 m high.",
        [Link("body", shapes, (0.55, 0.10, 0.08, 1.0), mass=2.0)],
        frames={"centre": ("body", (0, 0, height, 0, 0, 0)),
                "rim": ("body", (0, 0, height + lip, 0, 0, 0)),
                "knob": ("body", (-length / 2, width / 2 - 0.03, height / 2, 0, 0, PI))})


def pan_like(name, description, radius, height, handle_length, colour, handle_height=None,
             handle_radius=0.011, segments=12) -> Model:
    """A round container with one straight handle along its +x axis."""
    wall, bottom = 0.005, 0.006
    shapes = container_shapes(radius, height, wall, bottom=bottom, segments=segments, bottom_radius=radius * 0.85)
    handle_height = handle_height if handle_height is not None else height - 0.012
    handle_start = (radius, 0.0, handle_height)
    handle_end = (radius + handle_length, 0.0, handle_height)
    shapes.append(capsule_between(handle_start, handle_end, handle_radius))
    grasp_x = radius + handle_length * 0.65
    return Model(
        name, description, [Link("body", shapes, colour, mass=0.8)],
        frames={"centre": ("body", (0, 0, CLEARANCE + bottom, 0, 0, 0)),  # the inner floor
                "rim": ("body", (0, 0, height, 0, 0, 0)),
                "spout": ("body", (-radius, 0, height, 0, 0, PI)),
                "handle": ("body", (grasp_x, 0, handle_height, 0, 0, 0)),
                # Top grasp across the handle: tcp z down, fingers close along the body's y.
                "grasp": ("body", (grasp_x, 0, handle_height, PI, 0, 0))})


def frying_pan() -> Model:
    return pan_like("frying_pan", "Frying pan (E フライパン): 0.20 m wide, 0.04 m deep, 0.12 m handle.",
                    0.10, 0.04, 0.12, DARK)


def pot() -> Model:
    return pan_like("pot", "One-handled pot (E 鍋): 0.16 m wide, 0.10 m deep, 0.11 m handle.",
                    0.08, 0.10, 0.11, (0.62, 0.64, 0.70, 1.0))


def tool(name, description, handle_length, head_shapes, tip_x, colour, axis_height,
         handle_radius=0.009, tip_z=None) -> Model:
    """A hand tool lying on the table along its +x axis: handle from x=-handle_length to 0."""
    handle = capsule_between((-handle_length + handle_radius, 0, axis_height),
                             (-handle_radius, 0, axis_height), handle_radius)
    grasp_x = -handle_length * 0.55
    return Model(
        name, description, [Link("body", [handle, *head_shapes], colour, mass=0.08)],
        frames={"handle": ("body", (grasp_x, 0, axis_height, 0, 0, PI)),
                # Top grasp across the handle: tcp z down, fingers close along the tool's y.
                "grasp": ("body", (grasp_x, 0, axis_height, PI, 0, 0)),
                "tip": ("body", (tip_x, 0, axis_height if tip_z is None else tip_z, 0, 0, 0))})


def whisk() -> Model:
    axis = 0.027 + CLEARANCE  # the head's radius above the table
    head = [capsule_between((0.0, 0, axis), (0.06, 0, axis), 0.012),
            capsule_between((0.07, 0, axis), (0.11, 0, axis), 0.027)]
    return tool("whisk", "Balloon whisk (T 泡立て器) lying on the table, 0.27 m long.",
                0.12, head, 0.135, (0.85, 0.85, 0.88, 1.0), axis)


def ladle() -> Model:
    axis = 0.035 + CLEARANCE  # the cup's radius above the table
    head = [capsule_between((0.0, 0, axis), (0.08, 0, axis), 0.007),
            Shape("sphere", (0.035,), (0.115, 0, axis, 0, 0, 0))]
    return tool("ladle", "Ladle (T お玉) lying on the table, 0.27 m long; its cup opens upwards (+z).",
                0.12, head, 0.115, (0.95, 0.45, 0.10, 1.0), axis)


def turner() -> Model:
    axis = 0.022
    blade_z = 0.002 + CLEARANCE  # the blade's mid-plane (it is 0.004 m thick)
    head = [capsule_between((0.0, 0, axis), (0.03, 0, blade_z + 0.004), 0.006),
            Shape("box", (0.08, 0.07, 0.004), (0.07, 0, blade_z, 0, 0, 0))]
    return tool("turner", "Turner / spatula (T フライ返し) lying on the table, blade flat, 0.23 m long; "
                "its tip frame is the blade's centre.",
                0.12, head, 0.07, (0.10, 0.10, 0.12, 1.0), axis, tip_z=blade_z)


#: The pancake disc a batter poured on a cooking surface becomes (m): 12 cm across, 1 cm thick.
PANCAKE_RADIUS = 0.06
PANCAKE_THICKNESS = 0.01


def pancake() -> Model:
    """Food as a body: a thin disc, drawn as a cylinder, its collision a row of parallel capsules (the disc's
    thickness their diameter) whose ends stay inside its circle.  The model frame is the centre of the underside,
    z out of the side that lay on the surface; ``edge`` is on the rim at -x (the side a turner's blade goes in,
    the planner turns -x towards the robot)."""
    r, t = PANCAKE_RADIUS, PANCAKE_THICKNESS
    radius = t / 2
    shapes = [Shape("cylinder", (r, t), (0, 0, t / 2, 0, 0, 0), collide=False)]
    rows = 13
    for k in range(rows):
        y = -(r - radius) + k * 2 * (r - radius) / (rows - 1)
        half = math.sqrt(max(r * r - y * y, 0.0)) - radius
        if half > 1e-4:
            shapes.append(capsule_between((-half, y, t / 2), (half, y, t / 2), radius))
        else:
            shapes.append(Shape("sphere", (radius,), (0, y, t / 2, 0, 0, 0)))
    return Model(
        "pancake", "Pancake (ホットケーキ): the batter poured on a cooking surface as a body, 0.12 m across and "
        "0.01 m thick; centre is the underside's centre, rim the top face's, edge the rim at -x.",
        [Link("body", shapes, (0.85, 0.62, 0.30, 1.0), mass=0.05)],
        frames={"centre": ("body", (0, 0, 0, 0, 0, 0)),
                "rim": ("body", (0, 0, t, 0, 0, 0)),
                "edge": ("body", (-r, 0, 0, 0, 0, 0))})


def tongs() -> Model:
    """Closed kitchen tongs (also standing in for 菜箸): two arms side by side, their tips together."""
    axis = 0.012 + CLEARANCE
    head = [capsule_between((0.0, -0.008, axis), (0.10, -0.004, axis - 0.006), 0.006),
            capsule_between((0.0, 0.008, axis), (0.10, 0.004, axis - 0.006), 0.006)]
    return tool("tongs", "Kitchen tongs (T トング; 菜箸 too) lying on the table, closed, 0.22 m long; its tip frame is "
                "where the arms meet.", 0.12, head, 0.10, (0.75, 0.20, 0.15, 1.0), axis, handle_radius=0.008,
                tip_z=axis - 0.006)


def rubber_spatula() -> Model:
    axis = 0.012 + CLEARANCE
    blade_z = 0.003 + CLEARANCE
    head = [capsule_between((0.0, 0, axis), (0.03, 0, blade_z + 0.003), 0.005),
            Shape("box", (0.06, 0.045, 0.006), (0.06, 0, blade_z, 0, 0, 0))]
    return tool("rubber_spatula", "Rubber spatula (T ゴムベラ) lying on the table, blade flat, 0.21 m long; its tip "
                "frame is the blade's centre.", 0.12, head, 0.06, (0.90, 0.30, 0.35, 1.0), axis,
                handle_radius=0.008, tip_z=blade_z)


def spoon() -> Model:
    axis = 0.012 + CLEARANCE
    head = [capsule_between((0.0, 0, axis), (0.05, 0, axis), 0.005),
            Shape("sphere", (0.018,), (0.068, 0, 0.018 + CLEARANCE, 0, 0, 0))]
    return tool("spoon", "Spoon (T スプーン) lying on the table, 0.21 m long; its bowl opens upwards (+z).",
                0.12, head, 0.068, (0.80, 0.80, 0.82, 1.0), axis, handle_radius=0.007, tip_z=0.018 + CLEARANCE)


#: A folded kitchen paper (T キッチンペーパー) the robot wipes a pan with (m): a flat pad, its top pinched up into a ridge
#: the fingers hold (16 mm across, narrower than the open fingers' 50 mm) on a thin neck, high enough that the
#: closed fingers' ends stay clear of the pad.  Pad length (x), width (y), thickness; the ridge's height and radius.
PAPER_PAD = (0.06, 0.05, 0.010)
PAPER_RIDGE_Z, PAPER_RIDGE_RADIUS = 0.040, 0.008


def paper_towel() -> Model:
    """A wad of kitchen paper for wiping (planning/wiping.py): the pad's underside is the ``tip`` (z up, as a turner's
    blade: held ``flat`` it lies on a pan's floor), the ridge on top is grasped from above (fingers closing along y)."""
    length, width, thickness = PAPER_PAD
    pad_top = CLEARANCE + thickness
    shapes = [Shape("box", (length, width, thickness), (0, 0, CLEARANCE + thickness / 2, 0, 0, 0)),
              Shape("box", (0.04, 0.006, PAPER_RIDGE_Z - pad_top), (0, 0, (pad_top + PAPER_RIDGE_Z) / 2, 0, 0, 0)),
              capsule_between((-0.02, 0, PAPER_RIDGE_Z), (0.02, 0, PAPER_RIDGE_Z), PAPER_RIDGE_RADIUS)]
    return Model(
        "paper_towel", f"Folded kitchen paper (T キッチンペーパー, ペーパータオル): a {length:.2f} x {width:.2f} m pad, its top "
        "pinched into a ridge grasped from above; its tip frame is the pad's underside (z up).",
        [Link("body", shapes, (0.96, 0.96, 0.93, 1.0), mass=0.01)],
        frames={"grasp": ("body", (0, 0, PAPER_RIDGE_Z, PI, 0, 0)),
                "tip": ("body", (0, 0, CLEARANCE, 0, 0, 0))})


def lid(name, description, radius) -> Model:
    """A flat lid with a bar knob on top: it rests on a container's rim with its ``rim`` frame (the seat, its
    bottom centre) on the container's ``rim`` frame; grasped from above across the knob (along body x)."""
    thickness, knob_height, knob_radius, knob_half = 0.006, 0.03, 0.008, 0.02
    z = CLEARANCE + thickness / 2
    side = 2 * radius * math.cos(PI / 8)  # two crossed squares ~ an octagon, then a ring of flat boxes to the edge
    shapes = [Shape("box", (side * 0.77, side * 0.77, thickness), (0, 0, z, 0, 0, angle)) for angle in (0.0, PI / 4)]
    segments, ring = 12, 0.35 * radius
    for k in range(segments):
        angle = 2 * PI * k / segments
        middle = radius - ring / 2
        shapes.append(Shape("box", (ring, 2 * radius * math.tan(PI / segments), thickness),
                            (middle * math.cos(angle), middle * math.sin(angle), z, 0, 0, angle)))
    shapes.append(capsule_between((0, 0, CLEARANCE + thickness), (0, 0, knob_height - knob_radius), 0.006))
    shapes.append(capsule_between((-knob_half, 0, knob_height), (knob_half, 0, knob_height), knob_radius))
    return Model(
        name, description, [Link("body", shapes, (0.70, 0.72, 0.76, 1.0), mass=0.3)],
        frames={"rim": ("body", (0, 0, 0, 0, 0, 0)),  # the seat: on a container's rim frame when it covers it
                "handle": ("body", (0, 0, knob_height, 0, 0, 0)),
                # Top grasp across the knob: tcp z down, fingers close along the body's y.
                "grasp": ("body", (0, 0, knob_height, PI, 0, 0))})


def pot_lid() -> Model:
    return lid("pot_lid", "Lid of the pot (蓋): 0.176 m wide, a bar knob 0.03 m high; rests on the pot's rim.", 0.088)


def pan_lid() -> Model:
    return lid("pan_lid", "Lid of the frying pan (蓋): 0.216 m wide, a bar knob 0.03 m high; rests on the pan's rim.",
               0.108)


def hot_plate_lid() -> Model:
    """The hot plate's lid (蓋 on the griddle): a flat round lid 0.25 m across, wider than the 0.204 m between the
    lip's long sides, so that it rests on the lip round the griddle, its plate 12 mm above the lip as the round lids
    are let go over a pan's rim (and so above a pancake body, 0.01 m thick, and pieces laid on the griddle)."""
    return lid("hot_plate_lid", "Lid of the hot plate (蓋 on ホットプレート): 0.25 m wide, a bar knob 0.03 m high; rests "
               "on the griddle's lip.", 0.125)


def table() -> Model:
    size, thickness = 1.0, 0.04
    return Model(
        "table", "Table top, 1.0 x 1.0 m; its surface is the model's z = 0 (the robot stands at its centre).",
        [Link("body", [Shape("box", (size, size, thickness), (0, 0, -thickness / 2, 0, 0, 0))],
              (0.80, 0.68, 0.50, 1.0), mass=10.0)],
        frames={"centre": ("body", (0, 0, 0, 0, 0, 0))})


# --------------------------------------------------------------------------
# The robot: DENSO VP-6242, kinematics from spec/robot.md


ROBOT_JOINTS = [
    # name, parent, child, origin xyz (m), axis, lower, upper (rad)
    ("joint1", "base_link", "link1", (0, 0, 0.155), (0, 0, 1), -2.7925, 2.7925),
    ("joint2", "link1", "link2", (0, 0, 0.125), (0, -1, 0), -2.0944, 2.0944),
    ("joint3", "link2", "link3", (0, 0, 0.210), (0, -1, 0), -2.7925, 2.7925),
    ("joint4", "link3", "link4", (-0.075, 0, 0), (0, 0, 1), -2.7925, 2.7925),
    ("joint5", "link4", "link5", (0, 0, 0.210), (0, -1, 0), -2.0944, 2.0944),
    ("joint6", "link5", "link6", (0, 0, 0.070), (0, 0, 1), -6.283185, 6.283185),  # ±360°: the published 6.2832 is 360.0004°, past the controller
]

ROBOT_WHITE = (0.93, 0.93, 0.90, 1.0)


def vp6242() -> Model:
    link_shapes = {
        "base_link": [Shape("capsule", (0.07, 0.01), (0, 0, 0.08, 0, 0, 0))],
        "link1": [capsule_between((0, 0, 0.0), (0, 0, 0.09), 0.055),
                  capsule_between((0, -0.03, 0.125), (0, 0.03, 0.125), 0.05)],
        "link2": [capsule_between((0, 0, 0.03), (0, 0, 0.18), 0.04)],
        "link3": [capsule_between((0, 0, 0), (-0.075, 0, 0), 0.045)],
        "link4": [capsule_between((0, 0, 0.05), (0, 0, 0.14), 0.04)],
        "link5": [capsule_between((0, -0.025, 0), (0, 0.025, 0), 0.035)],
        "link6": [capsule_between((0, 0, -0.012), (0, 0, -0.004), 0.025)],
    }
    masses = {"base_link": 4.0, "link1": 2.0, "link2": 1.5, "link3": 1.0, "link4": 0.8,
              "link5": 0.4, "link6": 0.1}
    links = []
    # Each link's frame is its parent joint's frame; poses chain through relative_to.
    links.append(Link("base_link", link_shapes["base_link"], (0.35, 0.35, 0.38, 1.0), masses["base_link"]))
    for name, parent, child, xyz, axis, lower, upper in ROBOT_JOINTS:
        links.append(Link(child, link_shapes[child], ROBOT_WHITE, masses[child], pose=(*xyz, 0, 0, 0),
                          pose_relative_to=parent))
    joints = []
    for name, parent, child, xyz, axis, lower, upper in ROBOT_JOINTS:
        joints.append("\n".join([
            f'    <joint name="{name}" type="revolute">',
            f"      <parent>{parent}</parent>",
            f"      <child>{child}</child>",
            "      <axis>",
            f"        <xyz>{' '.join(fmt(v) for v in axis)}</xyz>",
            "        <limit>",
            f"          <lower>{fmt(lower)}</lower>",
            f"          <upper>{fmt(upper)}</upper>",
            "          <effort>100</effort>",
            f"          <velocity>{fmt(VELOCITY_LIMIT)}</velocity>",
            f"          <drake:acceleration>{fmt(ACCELERATION_LIMIT)}</drake:acceleration>",
            "        </limit>",
            "      </axis>",
            "    </joint>"]))
    return Model(
        "vp6242",
        "DENSO VP-6242 (kinematics of EASY-SPARC/VP6242_ROS as in spec/robot.md). "
        f"Velocity {VELOCITY_LIMIT} rad/s and acceleration {ACCELERATION_LIMIT} rad/s^2 are conservative "
        "placeholders. Links are enclosed by capsules.",
        links, joints,
        frames={"flange": ("link6", (0, 0, 0, 0, 0, 0))})


GRIPPER_TCP_Z = 0.10  # flange to tcp (m)
GRIPPER_OPEN_GAP = 0.05  # between the fingers' inner faces when open (m); the closed width is commanded per grasp
GRIPPER_FINGER_RADIUS = 0.008
GRIPPER_FINGER_Z = (0.05, GRIPPER_TCP_Z - 0.005)  # the finger capsule's segment along the body z (m)
GRIPPER_PALM = capsule_between((0, -0.03, 0.022), (0, 0.03, 0.022), 0.022)


def gripper() -> Model:
    tcp_z = GRIPPER_TCP_Z
    finger_radius = GRIPPER_FINGER_RADIUS
    y = GRIPPER_OPEN_GAP / 2 + finger_radius
    shapes = [GRIPPER_PALM]
    for sign in (-1, 1):
        shapes.append(capsule_between((0, sign * y, GRIPPER_FINGER_Z[0]), (0, sign * y, GRIPPER_FINGER_Z[1]),
                                      finger_radius))
    return Model(
        "gripper",
        "Two-finger gripper welded to the flange (link6). The fingers are modelled at their open width (0.05 m "
        "between their inner faces, the collision shapes set off along y); the job file and PacScript command "
        "the opening: the verifier measures the grasped object between the open fingers and writes that width "
        "in the grip command, and refuses a grasp that does not fit. Frame tcp is between the fingertips, z along "
        "the fingers, y the closing direction.",
        [Link("body", shapes, (0.30, 0.30, 0.32, 1.0), mass=0.3)],
        frames={"tcp": ("body", (0, 0, tcp_z, 0, 0, 0))})


def gripper_fingers() -> Model:
    """The same gripper with its fingers on prismatic joints (the verifier's model, docs/clearance.md).

    Joint ``finger_left_joint`` moves link ``finger_left`` along the body's +y, ``finger_right_joint`` moves
    link ``finger_right`` along -y;
    each joint's position is the distance (m) from the tcp's x-z plane to that finger's inner face, so the
    opening between the fingers is the sum of the two positions: 0 (closed on nothing) to GRIPPER_OPEN_GAP."""
    half = GRIPPER_OPEN_GAP / 2
    links = [Link("body", [GRIPPER_PALM], (0.30, 0.30, 0.32, 1.0), mass=0.2)]
    joints = []
    for side, sign in (("left", 1), ("right", -1)):
        finger = capsule_between((0, sign * GRIPPER_FINGER_RADIUS, GRIPPER_FINGER_Z[0]),
                                 (0, sign * GRIPPER_FINGER_RADIUS, GRIPPER_FINGER_Z[1]), GRIPPER_FINGER_RADIUS)
        links.append(Link(f"finger_{side}", [finger], (0.30, 0.30, 0.32, 1.0), mass=0.05, pose=(0, 0, 0, 0, 0, 0),
                          pose_relative_to="body"))
        joints.append("\n".join([
            f'    <joint name="finger_{side}_joint" type="prismatic">',
            "      <parent>body</parent>",
            f"      <child>finger_{side}</child>",
            "      <axis>",
            f"        <xyz>0 {sign} 0</xyz>",
            "        <limit>",
            "          <lower>0</lower>",
            f"          <upper>{fmt(half)}</upper>",
            "          <effort>50</effort>",
            "          <velocity>0.05</velocity>",
            "        </limit>",
            "      </axis>",
            "    </joint>"]))
    return Model(
        "gripper_fingers",
        "The two-finger gripper of gripper.sdf with its fingers on prismatic joints, for the verifier (the planner "
        "keeps gripper.sdf, the fingers fixed at their open width, an envelope of every closed position). Joint "
        "finger_left_joint (finger_right_joint) moves its finger along +y (-y); its position is the distance (m) "
        "from the tcp's x-z plane to the finger's inner face, 0 to 0.025, so the opening is their sum. The palm, "
        "the finger shapes and the tcp frame are gripper.sdf's.",
        links, joints, frames={"tcp": ("body", (0, 0, GRIPPER_TCP_Z, 0, 0, 0))})


# --------------------------------------------------------------------------
# Side-handled containers (the robot loads them into an appliance) and the appliances


def side_handle_shapes(radius, height, handle_z, reach=0.035, fin=0.008, fin_height=0.04) -> list[Shape]:
    """A vertical fin on the container's -x side (a mug's handle, a dish's side grip): ``reach`` (m) out from the
    wall, ``fin`` thick along y, ``fin_height`` tall round ``handle_z``."""
    return [Shape("box", (reach, fin, fin_height), (-(radius + reach / 2) + 0.001, 0, handle_z, 0, 0, 0))]


#: A side grasp approaches the handle from above and outside, this far below horizontal (rad).  Level, or 45 deg down,
#: the wrist comes 0.17 m (0.12 m) back towards the robot's base: measured with the VP-6242 alone on the table, a
#: handle at 0.26-0.30 m from the base axis was reached but not the point 0.06 m back along the approach (collisions
#: of link4 with link2); 60 deg down both are reached from 0.26 m out, at 0.043 and 0.08 m high.  The gripper still
#: passes an appliance's front opening with the wrist outside (a top grasp brings the wrist 0.17 m above the rim).
SIDE_GRASP_DOWN = PI / 3


def side_grasp_pose(radius, handle_z, reach=0.035):
    """A side grasp on the fin: tcp z (the approach direction) towards the container's centre (+x) and
    SIDE_GRASP_DOWN below horizontal, tcp y along the body's y (the fingers close across the fin)."""
    # tcp z = (cos d, 0, -sin d), tcp y = +y: a pitch of 90 deg + d about y.
    return (-(radius + reach / 2), 0.0, handle_z, 0.0, PI / 2 + SIDE_GRASP_DOWN, 0.0)


def side_handled(name, description, radius, height, colour, wall=0.005, bottom=0.005, segments=10) -> Model:
    """A round container with a side handle at -x (grasped from the side, :func:`side_grasp_pose`), its spout at
    +x opposite the handle."""
    handle_z = min(height * 0.6, height - 0.02) + CLEARANCE
    shapes = container_shapes(radius, height, wall, bottom=bottom, segments=segments) + \
        side_handle_shapes(radius, height, handle_z)
    frames = bowl_frames(radius, height, wall, bottom)
    frames["grasp"] = ("body", side_grasp_pose(radius, handle_z))
    frames["handle"] = ("body", (-(radius + 0.0175), 0, handle_z, 0, 0, PI))
    return Model(name, description, [Link("body", shapes, colour, mass=0.2)], frames=frames)


def heatproof_dish() -> Model:
    return side_handled("heatproof_dish", "Heat-proof dish (U 耐熱容器, 耐熱ボウル): 0.15 m wide, 0.065 m deep, a side "
                        "handle at -x (grasped from the side so that it can be loaded into the microwave).",
                        0.075, 0.065, (0.85, 0.92, 0.95, 1.0), segments=12)


def mug() -> Model:
    return side_handled("mug", "Mug (U マグカップ): 0.085 m wide, 0.095 m tall, a handle at -x grasped from the side.",
                        0.0425, 0.095, (0.92, 0.88, 0.80, 1.0), segments=8)


def ramekin() -> Model:
    return side_handled("ramekin", "Ramekin / pudding cup (U プリンカップ, ココット): 0.08 m wide, 0.05 m deep, a tab at "
                        "-x grasped from the side.", 0.04, 0.05, (0.96, 0.96, 0.93, 1.0), segments=8)


def colander() -> Model:
    """A colander: a bowl of wall boxes with a rim grasp (its holes are not modelled); the robot drains into it
    standing in a drain bowl (planning/drain.py)."""
    radius, height, wall, bottom = 0.09, 0.07, 0.006, 0.006
    return Model(
        "colander", "Colander (U ザル): 0.18 m wide, 0.07 m deep; the holes are not modelled.",
        [Link("body", container_shapes(radius, height, wall, bottom=bottom, segments=12, bottom_radius=0.065),
              (0.80, 0.82, 0.70, 1.0), mass=0.2)],
        frames=bowl_frames(radius, height, wall, bottom))


#: The baking tray (m): a toaster oven's 天板, small enough for the oven's cavity with its handle tab inside the
#: opening (OVEN_DEPTH): length along x (the loading axis), width, sheet thickness, lip height.  0.18 m long: on the
#: table its handle must be 0.26 m or more from the robot's base for the side grasp's approach (0.20 m long, its
#: centre 0.36 m out, the pose above the handle had no IK) while its far edge stays on the table (0.48 m).
BAKING_TRAY_LENGTH, BAKING_TRAY_WIDTH, BAKING_TRAY_THICKNESS, BAKING_TRAY_LIP = 0.18, 0.14, 0.004, 0.015
#: The tray's handle tab rises above the lip (m, its centre over the table): a side grasp this low keeps the fingers
#: clear of the table and of the oven's rack (a ramekin's handle height).
BAKING_TRAY_HANDLE_Z = 0.034

#: The bowl a colander stands in to drain (m): the colander's model frame stands on its feet at this height, the height
#: cookware stands at on a burner (kitchen.BURNER_SURFACE_M), so the composed kitchen seats it as it seats a pan.
DRAIN_BOWL_SEAT = 0.035


def drain_bowl() -> Model:
    """The bowl under a colander (ザルとボウル): the drained water goes into it; three feet inside hold the colander's
    bottom DRAIN_BOWL_SEAT above the table (its collision shapes start 4 mm above that) clear of the bowl's floor."""
    radius, height, wall, bottom = 0.11, 0.05, 0.006, 0.006
    shapes = container_shapes(radius, height, wall, bottom=bottom, segments=12, bottom_radius=0.09)
    foot_bottom = CLEARANCE + bottom
    for k in range(3):
        angle = 2 * PI * k / 3
        shapes.append(Shape("box", (0.02, 0.02, DRAIN_BOWL_SEAT - foot_bottom),
                            (0.05 * math.cos(angle), 0.05 * math.sin(angle),
                             foot_bottom + (DRAIN_BOWL_SEAT - foot_bottom) / 2, 0, 0, angle)))
    return Model(
        "drain_bowl", f"Bowl a colander stands in to drain (ザルとボウル): {2 * radius:.2f} m wide, {height:.2f} m deep, "
        f"three feet seating the colander {DRAIN_BOWL_SEAT:.3f} m above the table; no vocabulary word, so no recipe "
        "task puts food in it; the robot does not move it.",
        [Link("body", shapes, (0.50, 0.62, 0.70, 1.0), mass=0.3)],
        frames={"centre": ("body", (0, 0, DRAIN_BOWL_SEAT, 0, 0, 0)),  # where the colander's model frame stands
                "rim": ("body", (0, 0, height, 0, 0, 0))})


def baking_tray() -> Model:
    """An oven's baking tray: a flat sheet with a low lip and a vertical handle tab at -x, grasped from the side
    (:func:`side_grasp_pose`) so that it goes through an oven's front opening with the wrist outside.  A sheet laid
    on it (アルミ箔, クッキングシート: vocab/planning/models.tsv) is its lining, not a body of its own."""
    length, width, thickness, lip = BAKING_TRAY_LENGTH, BAKING_TRAY_WIDTH, BAKING_TRAY_THICKNESS, BAKING_TRAY_LIP
    shapes = [Shape("box", (length, width, thickness), (0, 0, CLEARANCE + thickness / 2, 0, 0, 0))]
    for sign in (-1, 1):
        shapes.append(Shape("box", (length, 0.006, lip), (0, sign * (width / 2 - 0.003), CLEARANCE + lip / 2, 0, 0, 0)))
        shapes.append(Shape("box", (0.006, width, lip), (sign * (length / 2 - 0.003), 0, CLEARANCE + lip / 2, 0, 0, 0)))
    shapes += side_handle_shapes(length / 2, lip, BAKING_TRAY_HANDLE_Z)
    return Model(
        "baking_tray", f"Baking tray (U 天板): {length:.2f} x {width:.2f} m, a {lip:.3f} m lip, a handle tab at -x "
        "grasped from the side (it goes into the oven).",
        [Link("body", shapes, (0.40, 0.40, 0.42, 1.0), mass=0.5)],
        frames={"centre": ("body", (0, 0, CLEARANCE + thickness, 0, 0, 0)),
                "rim": ("body", (0, 0, CLEARANCE + lip, 0, 0, 0)),
                "grasp": ("body", side_grasp_pose(length / 2, BAKING_TRAY_HANDLE_Z)),
                "handle": ("body", (-(length / 2 + 0.0175), 0, BAKING_TRAY_HANDLE_Z, 0, 0, PI))})


#: The microwave (m): a compact counter-top model, its front opening at -x facing the robot.  Outer box, wall
#: thickness, the inner cavity's height, the turntable's radius and thickness.
MICROWAVE_DEPTH, MICROWAVE_WIDTH, MICROWAVE_HEIGHT = 0.26, 0.34, 0.32
MICROWAVE_WALL, MICROWAVE_FLOOR = 0.02, 0.025
TURNTABLE_RADIUS, TURNTABLE_THICKNESS = 0.11, 0.005


def appliance_shell(depth: float, width: float, height: float, wall: float, floor: float) -> list[Shape]:
    """A counter-top appliance's shell round a cavity open at -x (m): floor, top, back wall, then the two side
    walls, as the microwave and the oven share it."""
    d, w, h, t, f = depth, width, height, wall, floor
    shapes = [Shape("box", (d, w, f), (0, 0, CLEARANCE + f / 2, 0, 0, 0)),  # floor
              Shape("box", (d, w, t), (0, 0, h - t / 2, 0, 0, 0)),  # top
              Shape("box", (t, w, h - CLEARANCE), (d / 2 - t / 2, 0, CLEARANCE + (h - CLEARANCE) / 2, 0, 0, 0))]
    for sign in (-1, 1):
        shapes.append(Shape("box", (d, t, h - CLEARANCE), (0, sign * (w / 2 - t / 2), CLEARANCE + (h - CLEARANCE) / 2,
                                                            0, 0, 0)))
    return shapes


def loading_frames(centre_x: float, stand_z: float, depth: float, height: float, wall: float,
                   inner_height: float) -> dict:
    """The frames of an appliance the robot loads (m): ``centre`` where a container stands (``stand_z`` high on the
    turntable or the rack, ``centre_x`` along the loading axis), ``load_grasp`` there with a side grasp's orientation
    (SIDE_GRASP_DOWN below horizontal, the handle towards the opening: the gripper holds a container standing there
    and slides it in and out with these axes), ``opening`` the front opening's centre (z into the cavity), ``rim``
    the cavity's ceiling over ``centre``."""
    return {"centre": ("body", (centre_x, 0, stand_z, 0, 0, 0)),
            "load_grasp": ("body", (centre_x, 0, stand_z, 0, PI / 2 + SIDE_GRASP_DOWN, 0)),
            "opening": ("body", (-depth / 2, 0, stand_z + inner_height / 2, 0, PI / 2, 0)),
            "rim": ("body", (centre_x, 0, height - wall, 0, 0, 0))}


def microwave() -> Model:
    """A counter-top microwave (E 電子レンジ) whose door is open: a shell of boxes (floor, top, back, two sides)
    round a cavity open at -x, and a turntable on the floor.  The door is not a body: a person or the appliance
    (a powered door) opens it before the robot loads and closes it for heating; opened, a side door is assumed
    swung clear of the arm.  Frames: ``centre`` on the turntable's top (where a container stands), ``load_grasp``
    there with a side grasp's axes (z into the cavity, SIDE_GRASP_DOWN below horizontal: the gripper's orientation
    holding a side-handled container on the turntable, its handle towards the opening), ``opening`` the front
    opening's centre (z into the cavity), ``rim`` the cavity's ceiling over the turntable."""
    d, w, h = MICROWAVE_DEPTH, MICROWAVE_WIDTH, MICROWAVE_HEIGHT
    t, f = MICROWAVE_WALL, MICROWAVE_FLOOR
    inner_h = h - t - f
    table_top = CLEARANCE + f + TURNTABLE_THICKNESS
    cx = -t / 2  # the cavity's centre along x (the back wall is at +x)
    shapes = appliance_shell(d, w, h, t, f)
    side = 2 * TURNTABLE_RADIUS * math.cos(PI / 8)
    for angle in (0.0, PI / 4):
        shapes.append(Shape("box", (side * 0.77, side * 0.77, TURNTABLE_THICKNESS),
                            (cx, 0, CLEARANCE + f + TURNTABLE_THICKNESS / 2, 0, 0, angle)))
    return Model(
        "microwave", f"Counter-top microwave (E 電子レンジ), door open: {d:.2f} x {w:.2f} x {h:.2f} m outside, a cavity "
        f"{d - t:.2f} deep, {w - 2 * t:.2f} wide, {inner_h:.3f} high open at -x, a turntable {2 * TURNTABLE_RADIUS:.2f} m "
        "across; the door is opened and closed by a person or the appliance, not by the robot.",
        [Link("body", shapes, (0.88, 0.88, 0.86, 1.0), mass=12.0)],
        frames=loading_frames(cx, table_top, d, h, t, inner_h))


#: The oven (m): a counter-top oven (オーブン, オーブントースター), its front opening at -x facing the robot.  Outer box,
#: wall and floor thickness, the rack's thickness over the floor.  0.30 m deep: the tray (BAKING_TRAY_LENGTH) stands on
#: the rack 0.015 m in front of the cavity's centre (OVEN_RACK_X), the tray's grasp 0.0275 m inside the opening (as the
#: dish's in the microwave: with the rack at the centre, 0.0425 m inside, the held tray's pose on the rack had no IK,
#: E601) and its back 0.055 m from the back wall; 0.34 m tall (0.02 m more than the microwave: the wrist passes
#: under the top's front edge).  Its footprint is about the microwave's (0.30 x 0.30 against 0.26 x 0.34 m).
OVEN_DEPTH, OVEN_WIDTH, OVEN_HEIGHT = 0.30, 0.30, 0.34
OVEN_WALL, OVEN_FLOOR, OVEN_RACK = 0.02, 0.025, 0.005
OVEN_RACK_X = -0.015


def oven() -> Model:
    """A counter-top oven (E オーブン, トースター) whose door is open: the microwave's shell (floor, top, back, two
    sides round a cavity open at -x) with a rack on the floor instead of a turntable.  The door is not a body: a
    person or the appliance opens it before the robot loads and closes it to bake; opened (a drop-down door) it is
    assumed clear of the arm.  The heating elements are not modelled.  Frames as the microwave's: ``centre`` on the
    rack's top where a tray or dish stands (OVEN_RACK_X), ``load_grasp`` there with a side grasp's axes,
    ``opening`` the front opening's centre (z into the cavity), ``rim`` the cavity's ceiling over the rack."""
    d, w, h = OVEN_DEPTH, OVEN_WIDTH, OVEN_HEIGHT
    t, f = OVEN_WALL, OVEN_FLOOR
    inner_h = h - t - f
    rack_top = CLEARANCE + f + OVEN_RACK
    cx = OVEN_RACK_X
    shapes = appliance_shell(d, w, h, t, f)
    # the rack: a plate over the floor, inside the walls
    shapes.insert(3, Shape("box", (d - t - 0.01, w - 2 * t - 0.01, OVEN_RACK),
                           (-t / 2, 0, CLEARANCE + f + OVEN_RACK / 2, 0, 0, 0)))
    return Model(
        "oven", f"Counter-top oven (E オーブン, オーブントースター), door open: {d:.2f} x {w:.2f} x {h:.2f} m outside, a "
        f"cavity {d - t:.2f} deep, {w - 2 * t:.2f} wide, {inner_h:.3f} high open at -x, a rack on its floor; the door "
        "is opened and closed by a person or the appliance, not by the robot.",
        [Link("body", shapes, (0.30, 0.30, 0.32, 1.0), mass=15.0)],
        frames=loading_frames(cx, rack_top, d, h, t, inner_h))

MODELS = [vp6242, gripper, gripper_fingers, table, hot_plate, frying_pan, pot, mixing_bowl, small_bowl, prep_cup,
          discard_bowl, bag_stand, ingredient_tray, plate, whisk, ladle, turner, tongs, rubber_spatula, spoon, paper_towel, pot_lid, pan_lid, hot_plate_lid, pancake,
          heatproof_dish, mug, ramekin, colander, drain_bowl, baking_tray, microwave, oven]


PACKAGE_XML = """<?xml version="1.0"?>
<package format="2">
  <name>kitchen_planner</name>
  <version>0.1.0</version>
  <description>SDFormat models and kitchen layouts (model directives) for kitchen_planner.</description>
  <maintainer email="kitchen-planner@example.invalid">kitchen_planner</maintainer>
  <license>BSD-3-Clause</license>
</package>
"""


def write_models(out_dir: pathlib.Path = MODELS_DIR) -> list[pathlib.Path]:
    """Write package.xml and every model into ``out_dir``; returns the files written."""
    out_dir = pathlib.Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    written = [out_dir / "package.xml"]
    written[0].write_text(PACKAGE_XML, encoding="utf-8")
    for make in MODELS:
        model = make()
        path = out_dir / f"{model.name}.sdf"
        path.write_text(model.xml(), encoding="utf-8")
        written.append(path)
    return written


if __name__ == "__main__":
    import sys

    write_models(pathlib.Path(sys.argv[1]) if len(sys.argv) > 1 else MODELS_DIR)
