# The map from the Drake model's joints to the DENSO controller's axes J1..J6.
#
# Read by kitchen_planner.export.load_joint_map (this file is its default).  For each controller axis:
#
#     J_k [deg] = sign * degrees(q[joint] [rad]) + offset_deg
#     q[joint] [rad] = radians((J_k [deg] - offset_deg) / sign)
#
#   joint       the model joint (models/sdf robot, spec/robot.md) that drives this axis
#   sign        1 or -1: -1 when the model's joint axis points the other way from the controller's
#   offset_deg  the controller's reading (deg) when the model joint is at zero
#   lower_deg, upper_deg  (optional, both or neither) the controller's software limits (deg); an export
#               whose mapped angles leave them is refused with [E713] before anything is written
#
# The default is the identity: the model is the public VP-6242 ROS description (EASY-SPARC/VP6242_ROS), whose
# driver passes joint angles to the controller unconverted apart from rad -> deg.  The limits below are the
# model's (spec/robot.md).  The arm's own header quotes J3 as 19..160 deg: that description's J3 zero may
# differ from your controller's.  Before running an export on a real arm, jog each axis on the teach pendant,
# compare with the model's joint of the same name, and set sign, offset and limits here.
controller: DENSO RC8, VP-6242
axes:
  J1: {joint: joint1, sign: 1, offset_deg: 0.0, lower_deg: -160.0, upper_deg: 160.0}
  J2: {joint: joint2, sign: 1, offset_deg: 0.0, lower_deg: -120.0, upper_deg: 120.0}
  J3: {joint: joint3, sign: 1, offset_deg: 0.0, lower_deg: -160.0, upper_deg: 160.0}
  J4: {joint: joint4, sign: 1, offset_deg: 0.0, lower_deg: -160.0, upper_deg: 160.0}
  J5: {joint: joint5, sign: 1, offset_deg: 0.0, lower_deg: -120.0, upper_deg: 120.0}
  J6: {joint: joint6, sign: 1, offset_deg: 0.0, lower_deg: -360.0, upper_deg: 360.0}
