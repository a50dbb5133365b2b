# The map from the Drake model's joints to the DENSO controller's axes J1..J6 (VP-6242, RC8).
#
# Read by kitchen_planner.export.load_joint_map (this file is its default).  For each controller axis:
#
#     J_k [deg] = sign * degrees(q[joint] [rad]) + offset_deg
#     q[joint] [rad] = radians((J_k [deg] - offset_deg) / sign)
#
#   joint       the model joint (models/sdf/vp6242.sdf, spec/robot.md) that drives this axis
#   sign        1 or -1: -1 when the model's joint axis points the other way from the controller's
#   offset_deg  the controller's reading (deg) when the model joint is at zero
#   lower_deg, upper_deg  the controller's motion range (deg); an export whose mapped angles leave it is refused
#               with [E713] before anything is written
#
# The evidence for every entry is in docs/joint-conventions.md.  In short: the model's J2, J3 and J5 turn about
# -y, the controller's positive J2/J3/J5 lean the arm forward and fold the elbow and wrist down, so those three
# axes change sign; no axis needs an offset.  The model's home (upper arm vertical, forearm level, tool down) then
# reads J(0, 0, 90, 0, 90, 0), the arm's usual DENSO reference posture; the ranges are the arm's published
# motion range (J3 19..160 deg), which the paper's Fig. 9 values (J3 19.97..121.55 deg) also fit; mapped
# through this file, Fig. 9's poses put the flange above the counter and within reach (tests/test_joint_map.py),
# and the identity map's J3 (-160..-74 deg for the pancake) leaves that range.
# Before running an export on a real arm, jog each axis on the teach pendant and compare.
controller: DENSO RC8, VP-6242
axes:
  J1: {joint: joint1, sign: 1, offset_deg: 0.0, lower_deg: -160.0, upper_deg: 160.0}
  J2: {joint: joint2, sign: -1, offset_deg: 0.0, lower_deg: -120.0, upper_deg: 120.0}
  J3: {joint: joint3, sign: -1, offset_deg: 0.0, lower_deg: 19.0, upper_deg: 160.0}
  J4: {joint: joint4, sign: 1, offset_deg: 0.0, lower_deg: -160.0, upper_deg: 160.0}
  J5: {joint: joint5, sign: -1, offset_deg: 0.0, lower_deg: -120.0, upper_deg: 120.0}
  J6: {joint: joint6, sign: 1, offset_deg: 0.0, lower_deg: -360.0, upper_deg: 360.0}
