# a ＜タレ＞ header: 「タレの材料」 refers to the group by its name
rule: "group header ＜X＞ referred to by name"
recipe: |
  鶏の甘辛焼き
  [ingredients]
  鶏もも肉 1枚
  ＜タレ＞
  醤油 大さじ2
  砂糖 大さじ1
  酒 大さじ1
  [steps]
  1. タレの材料を混ぜ合わせておく。
  2. フライパンで鶏もも肉を焼き、1を加えて煮からめる。
expect:
  - n: 1
    tasks:
      - [mix, "A:醤油", "A:砂糖", "A:酒"]
  - n: 2
    tasks:
      - [bake, "E:フライパン", "F:鶏もも肉"]
      - [add, "F:@1"]
      - [simmer]
