# Gold for c02-chinjaorosu.txt (batch A, written and annotated blind from the spec; CC0-1.0).
id: c02-chinjaorosu
recipe: c02-chinjaorosu.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:牛肉|牛もも肉"]
      - [add, "U:ボウル|ボール"]
      - [add, "A:しょうゆ", "A:酒", "F:片栗粉"]  # group ◎, in list order
      - [knead, "S:よく"]
    dropped: [not-procedure]  # step title fused by a full-width space (rule 9)
  - n: 2
    tasks:
      - [trim, "F:ピーマン"]  # the removed parts (stem, seeds) are not coded
      - [cut]
      - [cut, "F:たけのこ"]  # compound cut + align: first verb (rule 4)
  - n: 3
    tasks:
      - [mix, "A:オイスターソース", "A:しょうゆ", "A:砂糖", "A:鶏ガラスープの素", "S:よく"]  # group by name; tree marks are not part of the names
    dropped: [comment]
  - n: 4
    tasks:
      - [heat, "E:フライパン", "A:サラダ油"]
      - [add, "F:牛肉|牛もも肉"]
      - [mix]  # loosen-while: mix, then stir_fry (rule 2)
      - [stir_fry]
      - [transfer]  # colour-change clause is a state; sequence word not S
  - n: 5
    tasks:
      - [add, "E:フライパン", "A:油|サラダ油"]
      - [stir_fry, "F:ピーマン", "F:たけのこ", "C:high", "S:1分"]
  - n: 6
    tasks:
      - [add, "F:牛肉|牛もも肉"]
      - [add, "A:オイスターソース", "A:しょうゆ", "A:砂糖", "A:鶏ガラスープの素"]
      - [stir_fry, "S:手早く"]
    dropped: [comment, comment, conditional]  # ＊ notes; the last line's only action is optional by preference (rule 8)
