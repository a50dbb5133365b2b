# お玉 is one T word; 溶かし入れる takes the first verb (dissolve); さいの目に切った豆腐 gives cut
rule: "paper 4 word segmentation: ladle"
recipe: |
  豆腐の味噌汁
  [ingredients]
  だし 400ml
  豆腐 1/2丁
  味噌 大さじ2
  [steps]
  1. 鍋にだしを入れて温め、さいの目に切った豆腐を入れる。
  2. 火を止めて、お玉で味噌を溶かし入れる。
expect:
  - n: 1
    tasks:
      - [add, "E:鍋", "A:だし"]
      - [heat]
      - [cut, "F:豆腐"]
      - [add, "F:豆腐"]
  - n: 2
    tasks:
      - [heat_off]
      - [dissolve, "T:お玉", "A:味噌"]
