# 粗熱が取れたら is rest
rule: "3a.3 temporal clause rest"
recipe: |
  かぼちゃの煮物
  [ingredients]
  かぼちゃ 1/4個
  水 200ml
  砂糖 大さじ2
  醤油 大さじ1
  [steps]
  1. 鍋にかぼちゃと水、砂糖、醤油を入れて弱火で15分煮る。
  2. 火を止め、粗熱が取れたら器に盛る。
expect:
  - n: 1
    tasks:
      - [add, "E:鍋", "F:かぼちゃ", "A:水", "A:砂糖", "A:醤油"]
      - [simmer, "C:low", "S:15分"]
  - n: 2
    tasks:
      - [heat_off]
      - [rest]
      - [transfer, "U:器|皿"]
