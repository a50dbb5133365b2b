# 時々混ぜながら煮る: the S of the ながら clause stays on mix; roux is A
rule: "3a.2 nagara clause with modifiers"
recipe: |
  カレー
  [ingredients]
  玉ねぎ 1個
  水 400ml
  カレールウ 2かけ
  [steps]
  1. 鍋で玉ねぎを炒め、水を加えて煮立てる。
  2. 火を止めてカレールウを溶かし、時々混ぜながら弱火で10分煮る。
expect:
  - n: 1
    tasks:
      - [stir_fry, "E:鍋", "F:玉ねぎ"]
      - [add, "A:水"]
      - [boil]
  - n: 2
    tasks:
      - [heat_off]
      - [dissolve, "A:カレールウ"]
      - [mix, "S:時々"]
      - [simmer, "C:low", "S:10分"]
