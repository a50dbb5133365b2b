# a remark between instructions that contains a cooking verb (煮込むほど…美味しくなります) is a dropped comment
rule: "paper 3 redundant comments: remark with a cooking verb"
recipe: |
  ふろふき大根
  [ingredients]
  大根 1/2本
  だし 500ml
  [steps]
  1. 大根を3cm厚さの輪切りにして皮をむく。
  2. 鍋にだしと大根を入れ、弱火で30分煮る。じっくり煮込むほど味がしみて美味しくなります。
expect:
  - n: 1
    tasks:
      - [cut, "F:大根"]
      - [peel]
  - n: 2
    tasks:
      - [add, "E:鍋", "A:だし", "F:大根"]
      - [simmer, "C:low", "S:30分"]
    dropped: [comment]
