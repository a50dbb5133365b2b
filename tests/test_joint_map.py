"""The default joint map against the evidence: the paper's Fig. 9 poses land above the counter within reach, and
the identity map's J3 leaves the controller's range (docs/joint-conventions.md)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from kitchen_planner.errors import ExportError
from kitchen_planner.export import JointMap, load_joint_map
from kitchen_planner.planning.layout import load_layout
from kitchen_planner.verification.model import KitchenModel

# Fig. 9 of the paper (controller degrees J1..J6); "5,558" in the printed figure is read as 5.558.
FIG9 = np.array([
    (-116.659, 17.141, 110.886, -0.820, 57.328, 9.281),
    (-117.142, 43.131, 121.548, -0.068, 20.033, 11.718),  # the pose at which the gripper closes on F0
    (5.558, 40.698, 56.017, 4.371, 72.593, 3.279),
    (-17.338, 80.583, 19.969, 88.314, 110.000, 2.096),
    (-14.377, 87.443, 23.632, 113.123, 109.978, 5.714),
    (4.006, 60.714, 20.089, 6.901, 96.997, 10.001),
])
GRASP_ROW = 1
SHOULDER_HEIGHT_M = 0.280  # spec/robot.md: 155 + 125 mm
SHOULDER_TO_WRIST_M = 0.433  # spec/robot.md: the J5 centre is at most this far from the J2 axis
WRIST_TO_FLANGE_M = 0.070

IDENTITY = JointMap.from_dict({"axes": {f"J{k}": {"joint": f"joint{k}", "sign": 1, "offset_deg": 0.0}
                                        for k in range(1, 7)}})


@pytest.fixture(scope="module")
def model():
    return KitchenModel(load_layout(None))


def flange(model, joint_map, row):
    q = joint_map.to_model_rad(np.asarray(row, float))
    return model.flange_pose(q)


def test_default_map_ranges_are_the_published_ones():
    jm = load_joint_map()
    ranges = {a.axis: (a.lower_deg, a.upper_deg) for a in jm.axes}
    assert ranges == {"J1": (-160.0, 160.0), "J2": (-120.0, 120.0), "J3": (19.0, 160.0), "J4": (-160.0, 160.0),
                      "J5": (-120.0, 120.0), "J6": (-360.0, 360.0)}
    assert jm.limit_violation(FIG9) is None  # Fig. 9's values fit the controller's ranges


def test_fig9_poses_land_above_the_counter_within_reach(model):
    jm = load_joint_map()
    table_top = 0.0  # the default layout's table surface (z = 0, the robot stands on it)
    for row in FIG9:
        X = flange(model, jm, row)
        p = X.translation()
        assert p[2] > table_top + 0.05, f"flange at {p} for Fig. 9 row {row}"
        reach = math.hypot(math.hypot(p[0], p[1]), p[2] - SHOULDER_HEIGHT_M)
        assert reach <= SHOULDER_TO_WRIST_M + WRIST_TO_FLANGE_M + 1e-6
        # the model's joints stay inside the model's limits
        q = jm.to_model_rad(row)
        assert np.all(q >= model.q_lower - 1e-9) and np.all(q <= model.q_upper + 1e-9)
    # at the grasp of F0 the flange's z axis (towards the tool) points down at the counter
    z = flange(model, jm, FIG9[GRASP_ROW]).rotation().matrix()[:, 2]
    assert z[2] < -0.9


def test_model_home_reads_as_densos_reference_posture():
    home = np.radians([0.0, 0.0, -90.0, 0.0, -90.0, 0.0])  # upper arm up, forearm level, tool down
    np.testing.assert_allclose(load_joint_map().to_controller_deg(home), [0, 0, 90, 0, 90, 0], atol=1e-9)


def test_identity_map_puts_j3_outside_the_controller_range(model):
    """The arm works with its elbow folded forward (model joint3 < 0): the identity map's J3 is negative, outside
    19..160 deg, so an export through it is refused; the default map's J3 is inside."""
    limits = {"lower_deg": 19.0, "upper_deg": 160.0}
    data = {"axes": {f"J{k}": {"joint": f"joint{k}", "sign": 1, "offset_deg": 0.0} for k in range(1, 7)}}
    data["axes"]["J3"].update(limits)
    identity_with_range = JointMap.from_dict(data)
    home = np.radians([[0.0, 0.0, -90.0, 0.0, -90.0, 0.0]])
    violation = identity_with_range.limit_violation(identity_with_range.to_controller_deg(home))
    assert violation is not None and violation[1] == "J3" and violation[2] == pytest.approx(-90.0)
    assert load_joint_map().limit_violation(load_joint_map().to_controller_deg(home)) is None
    # and Fig. 9's J3 values read through the identity map bend the elbow backwards, away from the counter
    for row in FIG9:
        assert IDENTITY.to_model_rad(row)[2] > 0.0 > load_joint_map().to_model_rad(row)[2]


def test_export_through_the_identity_map_with_the_range_is_refused(tmp_path):
    from kitchen_planner.export import write_job_file
    from kitchen_planner.types import Plan, PlanSegment

    home = np.radians([0.0, 0.0, -90.0, 0.0, -90.0, 0.0])
    plan = Plan("r", "l", tuple(f"joint{k}" for k in range(1, 7)),
                (PlanSegment(0, 0, "home", "home", np.array([0.0]), home[None, :]),))
    path = tmp_path / "map.yaml"
    path.write_text("axes:\n" + "".join(
        f"  J{k}: {{joint: joint{k}, sign: 1, offset_deg: 0.0"
        + (", lower_deg: 19.0, upper_deg: 160.0" if k == 3 else "") + "}\n" for k in range(1, 7)), encoding="utf-8")
    with pytest.raises(ExportError) as error:
        write_job_file(plan, tmp_path / "job.txt", joint_map=path, verify=False)
    assert error.value.code == "E713" and "J3" in str(error.value)


def test_an_angle_at_a_limit_within_the_written_resolution_is_at_it_and_beyond_it_is_refused():
    """A solver leaves a joint a few micro-degrees past its bound: written with 3 decimals that is the limit itself;
    a thousandth of a degree past it is what the controller would see, and is refused."""
    jm = load_joint_map()
    axis = next(a for a in jm.axes if a.lower_deg is not None)
    k = jm.axes.index(axis)
    inside = np.array([[(a.lower_deg + a.upper_deg) / 2.0 if a.lower_deg is not None else 0.0 for a in jm.axes]])
    assert jm.limit_violation(inside) is None
    at_limit = inside.copy()
    at_limit[0, k] = axis.lower_deg - 0.0002
    assert jm.limit_violation(at_limit) is None
    beyond = inside.copy()
    beyond[0, k] = axis.lower_deg - 0.001
    assert jm.limit_violation(beyond) == (0, axis.axis, pytest.approx(axis.lower_deg - 0.001))
