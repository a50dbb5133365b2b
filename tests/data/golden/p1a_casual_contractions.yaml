# casual endings and contractions (しちゃいます, 入れといて, 炒めてく) still give their operations
rule: "paper 1 unique expressions: casual contractions"
recipe: |
  あめ色玉ねぎ
  [ingredients]
  玉ねぎ 1個
  バター 10g
  [steps]
  1. 玉ねぎはみじん切りにしちゃいます。
  2. お鍋にバターを入れといて、玉ねぎをじっくり炒めてく。
expect:
  - n: 1
    tasks:
      - [cut, "F:玉ねぎ"]
  - n: 2
    tasks:
      - [add, "E:お鍋|鍋", "A:バター"]
      - [stir_fry, "F:玉ねぎ", "S:じっくり"]
