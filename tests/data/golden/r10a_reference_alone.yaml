# a step reference alone is F:@N, also inside a list of foods
rule: "3a.10 reference alone"
recipe: |
  ハンバーグ
  [ingredients]
  合いびき肉 300g
  玉ねぎ 1/2個
  パン粉 大さじ3
  牛乳 大さじ2
  [steps]
  1. 玉ねぎをみじん切りにする。
  2. ボウルに合いびき肉、1、パン粉、牛乳を入れてよくこねる。
  3. 2を小判形に丸める。
  4. 熱したフライパンに3を並べ、中火で焼く。
expect:
  - n: 1
    tasks:
      - [cut, "F:玉ねぎ"]
  - n: 2
    tasks:
      - [add, "U:ボウル", "F:合いびき肉", "F:@1", "F:パン粉", "F:牛乳"]
      - [knead, "S:よく"]
  - n: 3
    tasks:
      - [shape, "F:@2"]
  - n: 4
    tasks:
      - [transfer, "C:heated", "E:フライパン", "F:@3"]
      - [bake, "C:medium"]
