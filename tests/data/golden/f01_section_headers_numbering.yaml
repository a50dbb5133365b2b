# [材料] / ［作り方］ headers, tab and full-width-space separated quantities, steps numbered 1) and "4　"
rule: "recipe format: headers, separators, step numbers"
recipe: |
  肉じゃが
  [材料]
  じゃがいも	3個
  玉ねぎ　1個
  牛肉 150g
  だし 300ml
  醤油 大さじ2
  ［作り方］
  1) じゃがいもは一口大に切る。
  2) 玉ねぎはくし切りにする。
  3) 鍋で牛肉を炒め、じゃがいもと玉ねぎを加えてさらに炒める。
  4　だしと醤油を加えて蓋をし、弱火で15分煮る。
expect:
  - n: 1
    tasks:
      - [cut, "F:じゃがいも"]
  - n: 2
    tasks:
      - [cut, "F:玉ねぎ"]
  - n: 3
    tasks:
      - [stir_fry, "E:鍋", "F:牛肉"]
      - [add, "F:じゃがいも", "F:玉ねぎ"]
      - [stir_fry]
  - n: 4
    tasks:
      - [add, "A:だし", "A:醤油"]
      - [cover]
      - [simmer, "C:low", "S:15分"]
