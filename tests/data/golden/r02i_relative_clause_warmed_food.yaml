# 温めた before a food (not a cookware noun) is a relative clause: a heat task with that food (rule 5 limits C:heated to cookware)
rule: "3a.2 relative clause heat"
recipe: |
  ホットミルク
  [ingredients]
  牛乳 200ml
  砂糖 小さじ1
  [steps]
  1. マグカップに砂糖を入れる。
  2. 温めた牛乳を注いで、よく混ぜる。
expect:
  - n: 1
    tasks:
      - [add, "U:マグカップ", "A:砂糖"]
  - n: 2
    tasks:
      - [heat, "F:牛乳"]
      - [pour, "F:牛乳"]
      - [mix, "S:よく"]
