# Gold for a04-chinjao-rosu.txt (written for this project, CC0-1.0; annotated blind from the spec).
id: a04-chinjao-rosu
recipe: a04-chinjao-rosu.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:豚肉|豚ロース薄切り肉"]
      - [knead, "A:酒", "A:しょうゆ", "F:片栗粉"]  # group A expanded in list order
    dropped: [comment]  # POINT line: explanation
  - n: 2
    tasks:
      - [cut, "F:ピーマン"]
      - [trim]  # seeds and pith are what is removed: not coded
      - [cut]
      - [cut, "F:たけのこ|ゆでたけのこ"]
    dropped: [comment]
  - n: 3
    tasks:
      - [mix, "U:器", "A:オイスターソース", "A:しょうゆ", "A:砂糖", "A:酒"]
  - n: 4
    tasks:
      - [add, "E:フライパン", "A:サラダ油"]
      - [heat, "C:medium"]
      - [add, "F:@1|豚肉"]
      - [mix]  # loosen-while clause (rule 2)
      - [stir_fry]
      - [add, "F:ピーマン", "F:たけのこ|ゆでたけのこ"]
      - [stir_fry, "C:high", "S:1分"]
  - n: 5
    tasks:
      - [pour, "F:@3"]
      - [mix, "S:手早く"]  # the whole-thing word is extent, not S
      - [pour, "A:ごま油"]
    dropped: [comment]
