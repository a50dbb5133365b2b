"""The verifier's own model: a resting object's shapes stand where its pose puts them, and it is measured as before.

The model keeps a resting object's shapes as anchored copies where it lies (its free body carries them only while
it moves with the hand): these tests check that the copies are the free body's shapes to the bit, that an object
set down somewhere else is found there and no longer where it was, and that a held object is measured against
the table again after it has rested (the filters declared anew).
"""

from __future__ import annotations

import numpy as np
from pydrake.math import RigidTransform

HOME = np.radians([0.0, 0.0, -90.0, 0.0, -90.0, 0.0])
BOWL = "ingredient_bowl_1"


def _shifted(pose: RigidTransform, dx: float = 0.0, dz: float = 0.0) -> RigidTransform:
    return RigidTransform(pose.rotation(), pose.translation() + np.array([dx, 0.0, dz]))


def test_resting_shapes_are_the_free_bodys_to_the_bit(kitchen):
    """The same signed distances (==) to the table and to each finger, resting (anchored copies) or moving (the
    free body), at the object's rest pose and at a pose it was set down at."""
    _, verifier, _ = kitchen
    model = verifier.model
    for pose in (model.rest_poses[BOWL], _shifted(model.rest_poses[BOWL], dx=0.04)):
        found = []
        for moving in ((BOWL,), ()):
            poses = dict(model.rest_poses)
            poses[BOWL] = RigidTransform(pose)  # a new pose object: set again
            model.set_state(HOME, poses, moving)
            found.append((model.distance_between(BOWL, "table"), model.finger_distances(BOWL)))
        assert found[0] == found[1]
    model.set_state(HOME, dict(model.rest_poses))


def test_an_object_set_down_in_the_hands_way_is_found_there_and_not_where_it_was(kitchen):
    _, verifier, _ = kitchen
    model = verifier.model

    def bowl_contact(poses):
        model.set_state(HOME, poses)
        model.set_opening(model.finger_opening_m)
        return [c for c in model.contacts(None, 0.06) if c.other_object == BOWL]

    assert bowl_contact(dict(model.rest_poses)) == []  # on the table, far from the hand at home
    poses = dict(model.rest_poses)
    poses[BOWL] = RigidTransform(model.tcp_pose(HOME).translation() - np.array([0.0, 0.0, 0.02]))
    found = bowl_contact(poses)
    assert found and min(c.distance_m for c in found) < 0.0, found  # the hand is inside it
    assert bowl_contact(dict(model.rest_poses)) == []  # set back: gone from the hand's way again


def test_a_held_object_is_measured_against_the_table_after_it_has_rested(kitchen):
    """Held 5 mm into the table it is refused-close (negative distance) each time it is held, and resting there
    the pair is not measured (objects are not measured against the kitchen)."""
    _, verifier, _ = kitchen
    model = verifier.model
    sunk = dict(model.rest_poses)
    sunk[BOWL] = _shifted(model.rest_poses[BOWL], dz=-0.005)
    for moving in ((BOWL,), (), (BOWL,)):
        model.set_state(HOME, sunk, moving)
        held = BOWL if moving else None
        table = [c for c in model.contacts(held, 0.06) if c.other == "table::body" and c.moving_is_held]
        if moving:
            assert table and min(c.distance_m for c in table) < 0.0
        else:
            assert table == []
    model.set_state(HOME, dict(model.rest_poses))


def test_the_hand_and_its_fingers_are_not_paired_in_the_query(kitchen):
    """The hand's body and its two fingers share one place in the chain: the verifier reports no pair of them, so
    SceneGraph's query must not compute one either (every query paid for the finger pair and dropped it).  With
    the fingers nearly closed and a query reaching 0.2 m, no returned pair has both shapes on the hand."""
    _, verifier, _ = kitchen
    model = verifier.model
    model.set_state(HOME, dict(model.rest_poses))
    model.set_opening(0.004)
    hand = {g for body in (model.plant.GetBodyByName("body", model.gripper), *model.finger_bodies)
            for g in model.plant.GetCollisionGeometriesForBody(body)}
    query = model.scene_graph.get_query_output_port().Eval(model.sg_context)
    pairs = query.ComputeSignedDistancePairwiseClosestPoints(0.2)
    assert pairs  # the arm's own links and the table are within reach of the query
    assert not [p for p in pairs if p.id_A in hand and p.id_B in hand]
    model.set_opening(model.finger_opening_m)


def _wrist_bent(k: int) -> np.ndarray:
    """Configurations near home with the wrist folded 20 deg further (the hand 20-45 mm from link4)."""
    rng = np.random.default_rng(k)
    return HOME + np.radians([0.0, 0.0, 0.0, 0.0, -20.0, 0.0]) + rng.uniform(-0.08, 0.08, 6)


def test_a_robot_pair_moves_apart_by_no_more_than_the_sweep(kitchen):
    """The bound the verifier's step rests on for the robot's own pairs, unhalved: along a straight joint move q ->
    q + dq, the distance between two of the robot's bodies changes by at most s * sum_k |dq_k| R_k (the lever radii
    that bound a moving body against the kitchen), since only the joints between the two bodies move one in the
    frame of the other.  Checked on every robot pair within 0.3 m at 20 folded-wrist configurations and random moves."""
    _, verifier, _ = kitchen
    model = verifier.model
    radii = model.lever_radii(None, None)
    poses = dict(model.rest_poses)
    checked = 0
    for k in range(20):
        q0 = _wrist_bent(k)
        dq = np.random.default_rng(100 + k).uniform(-0.25, 0.25, 6)
        sweep = float(np.abs(dq) @ radii)

        def robot_pairs(q):
            model.set_state(q, poses)
            return {(c.moving, c.other): c.distance_m for c in model.contacts(None, 0.3) if c.other_is_robot}

        start = robot_pairs(q0)
        for s in np.linspace(0.05, 1.0, 20):
            now = robot_pairs(q0 + s * dq)
            for pair, d0 in start.items():
                if pair in now:
                    assert abs(now[pair] - d0) <= s * sweep + 1e-9, (pair, d0, now[pair], s * sweep)
                    checked += 1
    assert checked > 100
    model.set_state(HOME, dict(model.rest_poses))


def test_the_slack_of_a_robot_pair_is_its_gap_to_the_self_margin(kitchen):
    """A measured configuration's slack is the least of its pairs' gaps to their bounds, the robot's own pairs
    included at their full gap (not halved: the previous test's bound), capped by the measuring distance."""
    from kitchen_planner.verification.path import SegmentLabel

    _, verifier, _ = kitchen
    model, s = verifier.model, verifier.settings
    walk = verifier.walker((SegmentLabel(1, "move", "move"),))
    found = 0
    for k in range(20):
        q = _wrist_bent(k)
        walk.start(q, float(k), 0)
        slack = walk.point_budget[0][0]
        model.set_state(q, dict(model.rest_poses))
        contacts = model.contacts(None, s.measure_within_m)
        gaps = [c.distance_m - (s.self_margin_m if c.other_is_robot else s.margin_m) for c in contacts]
        assert slack == min(gaps + [s.measure_within_m - s.margin_m])
        least = min(contacts, key=lambda c: c.distance_m - (s.self_margin_m if c.other_is_robot else s.margin_m),
                    default=None)
        found += least is not None and least.other_is_robot
    assert found  # some of the configurations are bound by a robot pair
    model.set_state(HOME, dict(model.rest_poses))
