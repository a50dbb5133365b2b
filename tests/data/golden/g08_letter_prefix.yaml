# a letter followed by white space (A 醤油 大さじ3) marks a group; Ａ full-width in the step is the same mark
rule: "group mark letter prefix"
recipe: |
  手羽元のさっぱり煮
  [ingredients]
  鶏手羽元 6本
  A 醤油 大さじ3
  A 酢 大さじ3
  A 砂糖 大さじ1
  A 水 100ml
  [steps]
  1. 鍋に鶏手羽元とＡを入れて中火にかける。
  2. 煮立ったら弱火にして20分煮る。
expect:
  - n: 1
    tasks:
      - [add, "E:鍋", "F:鶏手羽元", "A:醤油", "A:酢", "A:砂糖", "A:水"]
      - [heat, "C:medium"]
  - n: 2
    tasks:
      - [boil]
      - [heat, "C:low"]
      - [simmer, "S:20分"]
