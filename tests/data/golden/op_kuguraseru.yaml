# くぐらせる is marinate (spec section 3)
rule: "3 operation table: kuguraseru"
recipe: |
  豚しゃぶ
  [ingredients]
  豚肉 200g
  ポン酢 適量
  [steps]
  1. 鍋に湯を沸かし、豚肉をさっとくぐらせる。
  2. 器に盛り、ポン酢をかける。
expect:
  - n: 1
    tasks:
      - [boil, "E:鍋", "A:湯"]
      - [marinate, "F:豚肉", "S:さっと"]
  - n: 2
    tasks:
      - [transfer, "U:器|皿"]
      - [pour, "A:ポン酢"]
