# A compact kitchen: the hot plate front-left turned 38 degrees, the mixing bowl front-right,
# the plate to the right, ingredient bowls closer in on the left, tools behind on the right.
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
      translation: [0.2285, 0.1785, 0.0000]
      rotation: !Rpy {deg: [0, 0, 38.00]}
- add_model: {name: mixing_bowl, file: package://kitchen_planner/mixing_bowl.sdf}
- add_weld:
    parent: world
    child: mixing_bowl::body
    X_PC:
      translation: [0.2290, -0.1431, 0.0000]
      rotation: !Rpy {deg: [0, 0, -32.00]}
- add_model: {name: plate, file: package://kitchen_planner/plate.sdf}
- add_weld:
    parent: world
    child: plate::body
    X_PC:
      translation: [0.0624, -0.2934, 0.0000]
      rotation: !Rpy {deg: [0, 0, -78.00]}
- add_model: {name: ingredient_bowl_1, file: package://kitchen_planner/small_bowl.sdf}
- add_weld:
    parent: world
    child: ingredient_bowl_1::body
    X_PC:
      translation: [-0.0292, 0.2080, 0.0000]
      rotation: !Rpy {deg: [0, 0, 98.00]}
- add_model: {name: ingredient_bowl_2, file: package://kitchen_planner/small_bowl.sdf}
- add_weld:
    parent: world
    child: ingredient_bowl_2::body
    X_PC:
      translation: [-0.1144, 0.1761, 0.0000]
      rotation: !Rpy {deg: [0, 0, 123.00]}
- add_model: {name: ingredient_bowl_3, file: package://kitchen_planner/small_bowl.sdf}
- add_weld:
    parent: world
    child: ingredient_bowl_3::body
    X_PC:
      translation: [-0.1781, 0.1113, 0.0000]
      rotation: !Rpy {deg: [0, 0, 148.00]}
- add_model: {name: ingredient_bowl_4, file: package://kitchen_planner/small_bowl.sdf}
- add_weld:
    parent: world
    child: ingredient_bowl_4::body
    X_PC:
      translation: [0.0115, 0.3298, 0.0000]
      rotation: !Rpy {deg: [0, 0, 88.00]}
- add_model: {name: ingredient_bowl_5, file: package://kitchen_planner/small_bowl.sdf}
- add_weld:
    parent: world
    child: ingredient_bowl_5::body
    X_PC:
      translation: [-0.1129, 0.3101, 0.0000]
      rotation: !Rpy {deg: [0, 0, 110.00]}
- add_model: {name: ingredient_bowl_6, file: package://kitchen_planner/small_bowl.sdf}
- add_weld:
    parent: world
    child: ingredient_bowl_6::body
    X_PC:
      translation: [-0.2292, 0.2374, 0.0000]
      rotation: !Rpy {deg: [0, 0, 134.00]}
- add_model: {name: whisk, file: package://kitchen_planner/whisk.sdf}
- add_weld:
    parent: world
    child: whisk::body
    X_PC:
      translation: [-0.0653, -0.2620, 0.0000]
      rotation: !Rpy {deg: [0, 0, -104.00]}
- add_model: {name: ladle, file: package://kitchen_planner/ladle.sdf}
- add_weld:
    parent: world
    child: ladle::body
    X_PC:
      translation: [-0.1587, -0.2184, 0.0000]
      rotation: !Rpy {deg: [0, 0, -126.00]}
- add_model: {name: turner, file: package://kitchen_planner/turner.sdf}
- add_weld:
    parent: world
    child: turner::body
    X_PC:
      translation: [-0.2290, -0.1431, 0.0000]
      rotation: !Rpy {deg: [0, 0, -148.00]}
