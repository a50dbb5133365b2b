# adverbs of manner (コトコト, 時々) are S
rule: "3a.7 S adverbs of manner"
recipe: |
  牛すじ大根
  [ingredients]
  牛すじ 300g
  大根 1/2本
  水 600ml
  醤油 大さじ3
  [steps]
  1. 鍋に牛すじと大根、水、醤油を入れ、弱火でコトコト1時間煮込む。
  2. 時々アクを取る。
expect:
  - n: 1
    tasks:
      - [add, "E:鍋", "F:牛すじ", "F:大根", "A:水", "A:醤油"]
      - [simmer, "C:low", "S:コトコト", "S:1時間"]
  - n: 2
    tasks:
      - [skim, "S:時々"]
