# ふり入れる takes the first verb: sprinkle
rule: "3a.4 furi-ireru compound"
recipe: |
  鶏むね肉の下味
  [ingredients]
  鶏むね肉 1枚
  酒 大さじ1
  片栗粉 大さじ2
  [steps]
  1. ボウルに鶏むね肉と酒を入れて揉み込む。
  2. 片栗粉をふり入れて、よく混ぜる。
expect:
  - n: 1
    tasks:
      - [add, "U:ボウル", "F:鶏むね肉", "A:酒"]
      - [knead]
  - n: 2
    tasks:
      - [sprinkle, "F:片栗粉"]
      - [mix, "S:よく"]
