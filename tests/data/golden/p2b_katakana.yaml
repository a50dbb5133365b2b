# words written in katakana or hiragana where the list has 玉ねぎ
rule: "paper 2 database: katakana variant"
recipe: |
  豚玉炒め
  [ingredients]
  玉ねぎ 1個
  豚肉 200g
  [steps]
  1. タマネギを薄切りにする。
  2. フライパンで豚肉とたまねぎを炒める。
expect:
  - n: 1
    tasks:
      - [cut, "F:タマネギ|玉ねぎ"]
  - n: 2
    tasks:
      - [stir_fry, "E:フライパン", "F:豚肉", "F:たまねぎ|玉ねぎ"]
