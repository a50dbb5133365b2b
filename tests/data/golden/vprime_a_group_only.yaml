# a sentence naming only ingredients (◎の調味料を。) gets the complemented add, with every ◎ ingredient in list order
rule: "complemented V' (group mark only)"
recipe: |
  鶏の照り焼き
  [ingredients]
  鶏もも肉 1枚
  ◎醤油 大さじ2
  ◎みりん 大さじ2
  ◎砂糖 大さじ1
  [steps]
  1. フライパンで鶏もも肉をこんがり焼く。
  2. 余分な油を拭き取る。◎の調味料を。
  3. 煮からめて完成。
expect:
  - n: 1
    tasks:
      - [bake, "E:フライパン", "F:鶏もも肉", "S:こんがり"]
  - n: 2
    tasks:
      - [wipe]
      - [add, "A:醤油", "A:みりん", "A:砂糖"]
  - n: 3
    tasks:
      - [simmer]                                   # a sentence with an action is kept whole: nothing dropped
