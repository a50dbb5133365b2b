# 沸騰したら is a temporal clause with an operation verb: boil
rule: "3a.3 temporal clause boil"
recipe: |
  ほうれん草のおひたし
  [ingredients]
  ほうれん草 1束
  塩 少々
  [steps]
  1. 鍋に水を入れて火にかけ、沸騰したら塩を加える。
  2. ほうれん草を入れて1分茹でる。
expect:
  - n: 1
    tasks:
      - [add, "E:鍋", "A:水"]
      - [heat]
      - [boil]
      - [add, "A:塩"]
  - n: 2
    tasks:
      - [add, "F:ほうれん草"]
      - [parboil, "S:1分"]
