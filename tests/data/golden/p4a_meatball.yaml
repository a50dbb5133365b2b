# ミートボール is one food: no F:ミート and no U:ボウル from its ボール
rule: "paper 4 word segmentation: meatball"
recipe: |
  ミートボールのトマト煮
  [ingredients]
  ミートボール 12個
  トマト缶 1缶
  コンソメ 小さじ1
  [steps]
  1. 鍋にトマト缶とコンソメを入れて中火にかける。
  2. 煮立ったらミートボールを加え、弱火で10分煮込む。
expect:
  - n: 1
    tasks:
      - [add, "E:鍋", "F:トマト缶", "A:コンソメ"]
      - [heat, "C:medium"]
  - n: 2
    tasks:
      - [boil]
      - [add, "F:ミートボール"]
      - [simmer, "C:low", "S:10分"]
