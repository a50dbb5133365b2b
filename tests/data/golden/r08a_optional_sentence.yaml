# a sentence whose only action is optional (お好みで) is dropped as conditional
rule: "3a.8 optional sentence"
recipe: |
  冷やしそうめん
  [ingredients]
  そうめん 2束
  めんつゆ 適量
  青ねぎ 適量
  [steps]
  1. そうめんを茹でて、水気を切る。
  2. 器に盛り、めんつゆをかける。お好みで青ねぎを散らす。
expect:
  - n: 1
    tasks:
      - [parboil, "F:そうめん"]
      - [drain]
  - n: 2
    tasks:
      - [transfer, "U:器|皿"]
      - [pour, "A:めんつゆ"]
    dropped: [conditional]
