# 火にかける前に is a clause with no operation: no task, its codes attach to the next task
rule: "3a.5 clause with no operation (before heating)"
recipe: |
  ガーリックオイル
  [ingredients]
  オリーブオイル 大さじ2
  にんにく 1片
  [steps]
  1. にんにくを薄切りにする。
  2. 火にかける前に、フライパンにオリーブオイルとにんにくを入れる。
  3. 弱火でじっくり加熱する。
expect:
  - n: 1
    tasks:
      - [cut, "F:にんにく"]
  - n: 2
    tasks:
      - [add, "E:フライパン", "A:オリーブオイル", "F:にんにく"]
  - n: 3
    tasks:
      - [heat, "C:low", "S:じっくり"]
