# ホットプレート is one E word (not a プレート dish); adverbs in the state clause are not coded
rule: "paper 4 word segmentation: hot plate"
recipe: |
  ホットプレートパンケーキ
  [ingredients]
  ホットケーキミックス 200g
  卵 1個
  牛乳 150ml
  [steps]
  1. ボウルに卵と牛乳を入れて混ぜ、ホットケーキミックスを加えて混ぜる。
  2. ホットプレートを温め、お玉で生地を流し入れる。
  3. 表面にぷつぷつと穴があいてきたら裏返し、さらに2分焼く。
expect:
  - n: 1
    tasks:
      - [add, "U:ボウル", "F:卵", "F:牛乳"]
      - [mix]
      - [add, "F:ホットケーキミックス"]
      - [mix]
  - n: 2
    tasks:
      - [heat, "E:ホットプレート"]
      - [pour, "T:お玉", "F:生地"]
  - n: 3
    tasks:
      - [flip]
      - [bake, "S:2分"]
