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
