# a relative clause verb is a task with its head noun (切った玉ねぎ -> cut)
rule: "3a.2 relative clause"
recipe: |
  玉ねぎ炒め
  [ingredients]
  玉ねぎ 1個
  サラダ油 大さじ1
  [steps]
  1. 切った玉ねぎをフライパンで炒める
  2. 炒めた玉ねぎを皿に取り出す。
expect:
  - n: 1
    tasks:
      - [cut, "F:玉ねぎ"]
      - [stir_fry, "F:玉ねぎ", "E:フライパン"]
  - n: 2
    tasks:
      - [stir_fry, "F:玉ねぎ"]
      - [transfer, "F:玉ねぎ", "U:皿"]
