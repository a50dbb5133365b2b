# not S: the shape or size of a cut (斜めに, 薄く, 一口大) and すぐに
rule: "3a.7 not S: shape and size of a cut"
recipe: |
  ねぎま焼き
  [ingredients]
  長ねぎ 1本
  鶏もも肉 1枚
  [steps]
  1. 長ねぎを斜めに薄く切る。
  2. 鶏もも肉を一口大に切る。
  3. フライパンで鶏もも肉と長ねぎを焼き、すぐに皿に移す。
expect:
  - n: 1
    tasks:
      - [cut, "F:長ねぎ"]
  - n: 2
    tasks:
      - [cut, "F:鶏もも肉"]
  - n: 3
    tasks:
      - [bake, "E:フライパン", "F:鶏もも肉", "F:長ねぎ"]
      - [transfer, "U:皿"]
