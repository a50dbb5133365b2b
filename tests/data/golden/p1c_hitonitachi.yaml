# ひと煮立ちさせる is the listed 煮立たせる with a prefix: boil
rule: "paper 1 unique expressions: hitonitachi"
recipe: |
  肉じゃがの仕上げ
  [ingredients]
  じゃがいも 3個
  牛肉 150g
  醤油 大さじ2
  みりん 大さじ2
  [steps]
  1. 鍋で牛肉とじゃがいもを炒める。
  2. 醤油とみりんを加えてひと煮立ちさせる。
expect:
  - n: 1
    tasks:
      - [stir_fry, "E:鍋", "F:牛肉", "F:じゃがいも"]
  - n: 2
    tasks:
      - [add, "A:醤油", "A:みりん"]
      - [boil]
