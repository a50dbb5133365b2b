# 割り入れる is crack, 戻し入れる is add; 一旦 and 同じ give no codes; 半熟になったら is a state clause
rule: "3a.4 wari-ireru and modoshi-ireru"
recipe: |
  ニラ玉
  [ingredients]
  豚ひき肉 100g
  卵 2個
  ニラ 1/2束
  [steps]
  1. フライパンで豚ひき肉を炒めて、一旦取り出す。
  2. 同じフライパンに卵を割り入れ、半熟になったら1を戻し入れ、ニラを加えてさっと炒める。
expect:
  - n: 1
    tasks:
      - [stir_fry, "E:フライパン", "F:豚ひき肉"]
      - [transfer]
  - n: 2
    tasks:
      - [crack, "E:フライパン", "F:卵"]
      - [add, "F:@1"]
      - [add, "F:ニラ"]
      - [stir_fry, "S:さっと"]
