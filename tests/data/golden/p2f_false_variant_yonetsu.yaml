# 余熱 (residual heat) is not a script variant of 予熱 (preheat): 余熱で火を通す is heat with no heat id
rule: "paper 2 database: look-alike word"
recipe: |
  鶏ハム
  [ingredients]
  鶏むね肉 1枚
  水 1000ml
  [steps]
  1. 鍋に水を入れて沸騰させ、鶏むね肉を入れる。
  2. 火を止めて、余熱で30分火を通す。
expect:
  - n: 1
    tasks:
      - [add, "E:鍋", "A:水"]
      - [boil]
      - [add, "F:鶏むね肉"]
  - n: 2
    tasks:
      - [heat_off]
      - [heat, "S:30分"]
