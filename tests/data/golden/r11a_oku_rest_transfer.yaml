# 置く with a duration is rest, with only a place it is transfer
rule: "3a.11 oku with duration or place"
recipe: |
  豚の生姜焼き風
  [ingredients]
  豚ロース肉 2枚
  醤油 大さじ1
  玉ねぎ 1/4個
  [steps]
  1. ボウルに醤油とすりおろした玉ねぎを入れて混ぜる。
  2. 豚ロース肉を1に漬けて、常温で30分ほど置く。
  3. フライパンで2を焼き、皿に置く。
expect:
  - n: 1
    tasks:
      - [grate, "F:玉ねぎ"]
      - [add, "U:ボウル", "A:醤油", "F:玉ねぎ"]
      - [mix]
  - n: 2
    tasks:
      - [marinate, "F:豚ロース肉", "F:@1"]
      - [rest, "S:30分"]
  - n: 3
    tasks:
      - [bake, "E:フライパン", "F:@2"]
      - [transfer, "U:皿"]
