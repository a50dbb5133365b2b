"""Collision scenes are built without the models' visual elements (SceneGraph registers every shape it is given:
the visual ones were half of a scene build): bodies, frames and collision shapes are those of the full model, the
viewer's builder keeps the visuals, and the text left is valid SDF."""

from __future__ import annotations

from pydrake.geometry import Role
from pydrake.multibody.tree import BodyIndex, FrameIndex

from kitchen_planner.planning import scene as scene_module
from kitchen_planner.planning.layout import load_layout


def _contents(builder):
    plant, scene_graph = builder.plant(), builder.scene_graph()
    inspector = scene_graph.model_inspector()
    bodies = sorted(f"{plant.GetModelInstanceName(body.model_instance())}::{body.name()}"
                    for body in (plant.get_body(BodyIndex(k)) for k in range(plant.num_bodies())))
    frames = sorted((frame.name(), frame.body().name(), frame.GetFixedPoseInBodyFrame().GetAsMatrix34().tolist())
                    for frame in (plant.get_frame(FrameIndex(k)) for k in range(plant.num_frames())))

    def shapes(role):
        return sorted((plant.GetBodyFromFrameId(inspector.GetFrameId(g)).name(), inspector.GetName(g),
                       type(inspector.GetShape(g)).__name__, inspector.GetPoseInFrame(g).GetAsMatrix34().tolist())
                      for g in inspector.GetAllGeometryIds(role))
    return bodies, frames, shapes(Role.kProximity), shapes(Role.kIllustration)


def test_a_collision_scene_has_the_models_bodies_frames_and_collision_shapes_and_no_visuals():
    layout = load_layout()
    full = _contents(scene_module.make_builder(layout, None, free_objects=True))
    bare = _contents(scene_module.make_builder(layout, None, free_objects=True, visuals=False))
    assert full[0] == bare[0] and full[1] == bare[1] and full[2] == bare[2]
    assert full[2] and full[3] and not bare[3]


def test_the_scene_builds_collision_only_and_the_viewer_builder_keeps_visuals():
    scene = scene_module.build_scene(load_layout())
    assert not scene.scene_graph.model_inspector().GetAllGeometryIds(Role.kIllustration)
    assert scene.scene_graph.model_inspector().GetAllGeometryIds(Role.kProximity)


def test_visual_elements_are_removed_whole_and_nothing_else():
    text = ('<link name="body"><visual name="a"><geometry><box><size>1 1 1</size></box></geometry></visual>'
            '<collision name="c"><geometry><box><size>1 1 1</size></box></geometry></collision>'
            '<visual name="b"/><visualise>kept</visualise></link>')
    assert scene_module._VISUAL.sub("", text) == (
        '<link name="body"><collision name="c"><geometry><box><size>1 1 1</size></box></geometry></collision>'
        '<visualise>kept</visualise></link>')
