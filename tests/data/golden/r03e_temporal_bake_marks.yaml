# 焼き目がついたらひっくり返す is bake then flip (spec section 2: temporal clauses are not conditionals)
rule: "3a.3 temporal clause bake"
recipe: |
  パンケーキ
  [ingredients]
  ホットケーキミックス 150g
  卵 1個
  牛乳 100ml
  [steps]
  1. ボウルに卵と牛乳を入れて混ぜ、ホットケーキミックスを加えてよく混ぜる。
  2. フライパンに生地を流し入れ、焼き目がついたらひっくり返す。
expect:
  - n: 1
    tasks:
      - [add, "U:ボウル", "F:卵", "F:牛乳"]
      - [mix]
      - [add, "F:ホットケーキミックス"]
      - [mix, "S:よく"]
  - n: 2
    tasks:
      - [pour, "E:フライパン", "F:生地"]
      - [bake]
      - [flip]
