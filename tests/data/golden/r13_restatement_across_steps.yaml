# a temporal clause restates the operation instructed just before, also across a step boundary
rule: "3a.13 restatement across a step boundary"
recipe: |
  じゃがいもの煮物
  [ingredients]
  じゃがいも 2個
  だし 300ml
  [steps]
  1. 鍋にじゃがいもとだしを入れて煮る。
  2. 煮えたら器に盛る。
expect:
  - n: 1
    tasks:
      - [add, "E:鍋", "F:じゃがいも", "A:だし"]
      - [simmer]
  - n: 2
    tasks:
      - [transfer, "U:器|皿"]
