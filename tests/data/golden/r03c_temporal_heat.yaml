# 温まったら is heat; 一旦 and 同じ give no codes
rule: "3a.3 temporal clause heat"
recipe: |
  豚肉と玉ねぎの照り焼き
  [ingredients]
  豚肉 150g
  玉ねぎ 1個
  醤油 大さじ1
  みりん 大さじ1
  [steps]
  1. フライパンで豚肉を炒め、一旦取り出す。
  2. 同じフライパンで玉ねぎを炒める。
  3. 1を戻し入れて醤油とみりんを加え、温まったら火を止める。
expect:
  - n: 1
    tasks:
      - [stir_fry, "E:フライパン", "F:豚肉"]
      - [transfer]
  - n: 2
    tasks:
      - [stir_fry, "E:フライパン", "F:玉ねぎ"]
  - n: 3
    tasks:
      - [add, "F:@1"]
      - [add, "A:醤油", "A:みりん"]
      - [heat]
      - [heat_off]
