# 油を熱したフライパン: a separate heat task with its own object, before the task that uses the pan
rule: "3a.5 heated cookware with its own object"
recipe: |
  豚キャベツ
  [ingredients]
  豚バラ肉 150g
  キャベツ 2枚
  サラダ油 小さじ1
  [steps]
  1. キャベツをざく切りにする。
  2. サラダ油を熱したフライパンで豚バラ肉を炒め、キャベツを加えて炒め合わせる。
expect:
  - n: 1
    tasks:
      - [cut, "F:キャベツ"]
  - n: 2
    tasks:
      - [heat, "A:サラダ油", "E:フライパン"]
      - [stir_fry, "E:フライパン", "F:豚バラ肉"]
      - [add, "F:キャベツ"]
      - [stir_fry]
