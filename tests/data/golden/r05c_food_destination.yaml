# a food named as destination (豆腐の上に) is an F code of that task
rule: "3a.5 food as destination (on top of)"
recipe: |
  冷奴
  [ingredients]
  豆腐 1丁
  ねぎ 適量
  醤油 少々
  [steps]
  1. 豆腐を器に盛る。
  2. 豆腐の上に刻んだねぎをのせ、醤油をかける。
expect:
  - n: 1
    tasks:
      - [transfer, "F:豆腐", "U:器|皿"]
  - n: 2
    tasks:
      - [cut, "F:ねぎ"]                             # relative clause (rule 2)
      - [transfer, "F:豆腐", "F:ねぎ"]
      - [pour, "A:醤油"]
