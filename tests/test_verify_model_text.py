"""The verifier's model reads each model file's text once and parses the text without its visual elements (Drake
parses an SDF given as text in a few ms, the same file by name in about 80 ms): the bodies and collision shapes
are those parsing the file by name gives, and a file Drake refuses as text still fails with an error that names
the file."""

from __future__ import annotations

import pytest
from pydrake.geometry import Role
from pydrake.multibody.parsing import Parser
from pydrake.multibody.plant import AddMultibodyPlantSceneGraph
from pydrake.systems.framework import DiagramBuilder

from kitchen_planner.planning.layout import model_file, package_xml_path
from kitchen_planner.verification import model as verifier_model

MODELS = ("package://kitchen_planner/vp6242.sdf", "package://kitchen_planner/gripper_fingers.sdf",
          "package://kitchen_planner/mixing_bowl.sdf", "package://kitchen_planner/pancake.sdf")


def _collision_shapes(add) -> list:
    """(body, shape name, shape type, pose in the body as 3x4 floats) of every collision shape a fresh plant gets
    from ``add(parser)``."""
    builder = DiagramBuilder()
    plant, scene_graph = AddMultibodyPlantSceneGraph(builder, 0.0)
    parser = Parser(plant)
    parser.package_map().AddPackageXml(str(package_xml_path()))
    add(parser)
    plant.Finalize()
    inspector = scene_graph.model_inspector()
    found = []
    for geometry in inspector.GetAllGeometryIds(Role.kProximity):
        body = plant.GetBodyFromFrameId(inspector.GetFrameId(geometry))
        found.append((body.name(), inspector.GetName(geometry), type(inspector.GetShape(geometry)).__name__,
                      inspector.GetPoseInFrame(geometry).GetAsMatrix34().tolist()))
    return sorted(found)


@pytest.mark.parametrize("url", MODELS)
def test_a_model_parsed_from_its_text_is_the_model_parsed_by_name(url):
    path = model_file(url)
    by_name = _collision_shapes(lambda parser: parser.AddModels(str(path)))
    from_text = _collision_shapes(lambda parser: verifier_model._add_model_file(parser, path))
    assert by_name and from_text == by_name


def test_the_verifiers_model_has_no_visual_shapes(kitchen):
    _, verifier, _ = kitchen
    inspector = verifier.model.scene_graph.model_inspector()
    assert inspector.GetAllGeometryIds(Role.kProximity) and not inspector.GetAllGeometryIds(Role.kIllustration)


def test_a_file_read_as_text_is_read_once(tmp_path, monkeypatch):
    path = tmp_path / "box.sdf"
    path.write_text('<?xml version="1.0"?><sdf version="1.7"><model name="box"><link name="body">'
                    '<collision name="c"><geometry><box><size>0.1 0.1 0.1</size></box></geometry></collision>'
                    '</link></model></sdf>', encoding="utf-8")
    monkeypatch.setattr(verifier_model, "_MODEL_TEXTS", {})
    assert len(_collision_shapes(lambda parser: verifier_model._add_model_file(parser, path))) == 1
    path.write_text("not read again", encoding="utf-8")
    assert len(_collision_shapes(lambda parser: verifier_model._add_model_file(parser, path))) == 1


def test_a_file_drake_refuses_as_text_fails_naming_the_file(tmp_path, monkeypatch):
    path = tmp_path / "broken.sdf"
    path.write_text('<?xml version="1.0"?><sdf version="1.7"><model name="broken"><link name="body">'
                    '</model></sdf>', encoding="utf-8")
    monkeypatch.setattr(verifier_model, "_MODEL_TEXTS", {})
    with pytest.raises(RuntimeError, match="broken.sdf"):
        _collision_shapes(lambda parser: verifier_model._add_model_file(parser, path))
