# full-width digits give half-width S numbers and references (１８０度 -> S:180度, ２を -> F:@2)
rule: "3a.7 full-width digits"
recipe: |
  焼き芋
  [ingredients]
  さつまいも 1本
  [steps]
  1. さつまいもをよく洗う。
  2. １８０度のオーブンで４０分焼く。
  3. ２を１０分ほど置いて、食べやすく切る。
expect:
  - n: 1
    tasks:
      - [wash, "F:さつまいも", "S:よく"]
  - n: 2
    tasks:
      - [bake, "S:180度", "E:オーブン", "S:40分"]
  - n: 3
    tasks:
      - [rest, "F:@2", "S:10分"]
      - [cut]
