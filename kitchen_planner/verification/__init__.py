"""The independent verifier: the controller's executed path checked in the verifier's own model.

Pipeline: :mod:`path` (what the controller executes: points, blends, grip events) -> :mod:`model` (the verifier's
own Drake plant of the layout, free objects it places itself, swept-motion bounds) -> :mod:`verifier`
(clearance margin over the swept motion, tilt of held contents, grasps and finger widths, blends) and
:mod:`timing` (velocity, acceleration, jerk of timed samples).  Errors: ExportError E731 clearance, E732
velocity, E733 acceleration, E734 jerk, E735 tilt, E736 grasp or finger width, E737 joint limit, E738 the
model, E739 written text and program disagree, E730 food bodies (a track malformed, a resting body moving, a carried
one off its tool, one come to rest off its surface); each names step, primitive and time.
"""

from kitchen_planner.verification.path import ExecutedPath, GripEvent, PathPoint, SegmentLabel, plan_polyline
from kitchen_planner.verification.timing import check_timed_samples
from kitchen_planner.verification.verifier import PathReport, Verifier, VerifierSettings

__all__ = ["ExecutedPath", "GripEvent", "PathPoint", "SegmentLabel", "plan_polyline", "check_timed_samples",
           "PathReport", "Verifier", "VerifierSettings"]
