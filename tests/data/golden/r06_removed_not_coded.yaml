# what drain and wipe remove (水気, 油) is not coded; the food drained is
rule: "3a.6 what drain, wipe and skim remove"
recipe: |
  豆腐ステーキ
  [ingredients]
  木綿豆腐 1丁
  ごま油 小さじ2
  醤油 大さじ1
  [steps]
  1. 木綿豆腐の水気を切り、食べやすい大きさに切る。
  2. フライパンにごま油を熱して豆腐を並べ、両面をこんがり焼く。
  3. フライパンの余分な油を拭き取り、醤油を回しかける。
expect:
  - n: 1
    tasks:
      - [drain, "F:木綿豆腐"]
      - [cut]
  - n: 2
    tasks:
      - [heat, "E:フライパン", "A:ごま油"]
      - [transfer, "F:豆腐|木綿豆腐"]
      - [bake, "S:こんがり"]
  - n: 3
    tasks:
      - [wipe, "E:フライパン"]                      # no A:油
      - [pour, "A:醤油"]
