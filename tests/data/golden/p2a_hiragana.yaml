# words written in hiragana where the list has kanji (にんじん for 人参, しょうゆ for 醤油)
rule: "paper 2 database: hiragana variant"
recipe: |
  にんじんのきんぴら
  [ingredients]
  人参 1本
  ごま油 小さじ1
  醤油 小さじ2
  白ごま 適量
  [steps]
  1. にんじんを千切りにする。
  2. フライパンにごま油を熱し、にんじんを炒める。
  3. しょうゆを加えて炒め、白ごまをふる。
expect:
  - n: 1
    tasks:
      - [cut, "F:にんじん|人参"]
  - n: 2
    tasks:
      - [heat, "E:フライパン", "A:ごま油"]
      - [stir_fry, "F:にんじん|人参"]
  - n: 3
    tasks:
      - [add, "A:しょうゆ|醤油"]
      - [stir_fry]
      - [sprinkle, "F:白ごま"]
