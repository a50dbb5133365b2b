# an optional clause at the start of a sentence with another action is kept too
rule: "3a.8 optional clause first"
recipe: |
  焼きおにぎり
  [ingredients]
  ご飯 300g
  塩 少々
  醤油 小さじ2
  [steps]
  1. お好みで塩をふり、ご飯を三角に形を整える。
  2. フライパンで両面を焼き、醤油を塗る。
expect:
  - n: 1
    tasks:
      - [sprinkle, "A:塩"]
      - [shape, "F:ご飯"]
  - n: 2
    tasks:
      - [bake, "E:フライパン"]
      - [spread, "A:醤油"]
