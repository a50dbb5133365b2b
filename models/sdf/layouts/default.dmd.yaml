# The default kitchen, like the paper's: the VP-6242 at the world origin on the table, the hot
# plate in front of it, the mixing bowl front-left, the plate front-right, six ingredient bowls
# behind on the left and the whisk, ladle and turner lying behind on the right (handles towards
# the robot, graspable from above).  Coordinates: x forward, y left, z up (m); yaw in degrees.
# The vocab/E.tsv, U.tsv and T.tsv base_position columns match this file (tests/test_layout.py).
directives:
- add_model: {name: vp6242, file: package://kitchen_planner/vp6242.sdf}
- add_weld: {parent: world, child: vp6242::base_link}
- add_model: {name: gripper, file: package://kitchen_planner/gripper.sdf}
- add_weld: {parent: vp6242::link6, child: gripper::body}
- add_model: {name: table, file: package://kitchen_planner/table.sdf}
- add_weld:
    parent: world
    child: table::body
    X_PC:
      translation: [0.0000, 0.0000, 0.0000]
      rotation: !Rpy {deg: [0, 0, 0.00]}
- add_model: {name: hot_plate, file: package://kitchen_planner/hot_plate.sdf}
- add_weld:
    parent: world
    child: hot_plate::body
    X_PC:
      translation: [0.3000, 0.0000, 0.0000]
      rotation: !Rpy {deg: [0, 0, 0.00]}
- add_model: {name: mixing_bowl, file: package://kitchen_planner/mixing_bowl.sdf}
- add_weld:
    parent: world
    child: mixing_bowl::body
    X_PC:
      translation: [0.1141, 0.2447, 0.0000]
      rotation: !Rpy {deg: [0, 0, 65.00]}
- add_model: {name: plate, file: package://kitchen_planner/plate.sdf}
- add_weld:
    parent: world
    child: plate::body
    X_PC:
      translation: [0.1141, -0.2447, 0.0000]
      rotation: !Rpy {deg: [0, 0, -65.00]}
- add_model: {name: ingredient_bowl_1, file: package://kitchen_planner/small_bowl.sdf}
- add_weld:
    parent: world
    child: ingredient_bowl_1::body
    X_PC:
      translation: [-0.0382, 0.2167, 0.0000]
      rotation: !Rpy {deg: [0, 0, 100.00]}
- add_model: {name: ingredient_bowl_2, file: package://kitchen_planner/small_bowl.sdf}
- add_weld:
    parent: world
    child: ingredient_bowl_2::body
    X_PC:
      translation: [-0.1230, 0.1824, 0.0000]
      rotation: !Rpy {deg: [0, 0, 124.00]}
- add_model: {name: ingredient_bowl_3, file: package://kitchen_planner/small_bowl.sdf}
- add_weld:
    parent: world
    child: ingredient_bowl_3::body
    X_PC:
      translation: [-0.1866, 0.1166, 0.0000]
      rotation: !Rpy {deg: [0, 0, 148.00]}
- add_model: {name: ingredient_bowl_4, file: package://kitchen_planner/small_bowl.sdf}
- add_weld:
    parent: world
    child: ingredient_bowl_4::body
    X_PC:
      translation: [-0.0122, 0.3498, 0.0000]
      rotation: !Rpy {deg: [0, 0, 92.00]}
- add_model: {name: ingredient_bowl_5, file: package://kitchen_planner/small_bowl.sdf}
- add_weld:
    parent: world
    child: ingredient_bowl_5::body
    X_PC:
      translation: [-0.1424, 0.3197, 0.0000]
      rotation: !Rpy {deg: [0, 0, 114.00]}
- add_model: {name: ingredient_bowl_6, file: package://kitchen_planner/small_bowl.sdf}
- add_weld:
    parent: world
    child: ingredient_bowl_6::body
    X_PC:
      translation: [-0.2518, 0.2431, 0.0000]
      rotation: !Rpy {deg: [0, 0, 136.00]}
- add_model: {name: whisk, file: package://kitchen_planner/whisk.sdf}
- add_weld:
    parent: world
    child: whisk::body
    X_PC:
      translation: [-0.0469, -0.2659, 0.0000]
      rotation: !Rpy {deg: [0, 0, -100.00]}
- add_model: {name: ladle, file: package://kitchen_planner/ladle.sdf}
- add_weld:
    parent: world
    child: ladle::body
    X_PC:
      translation: [-0.1431, -0.2290, 0.0000]
      rotation: !Rpy {deg: [0, 0, -122.00]}
- add_model: {name: turner, file: package://kitchen_planner/turner.sdf}
- add_weld:
    parent: world
    child: turner::body
    X_PC:
      translation: [-0.2184, -0.1587, 0.0000]
      rotation: !Rpy {deg: [0, 0, -144.00]}
