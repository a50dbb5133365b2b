# Gold for b01-chinjao-rosu.txt (written for this project, CC0-1.0). Steps are blank-line separated blocks.
id: b01-chinjao-rosu
recipe: b01-chinjao-rosu.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:牛肉|牛もも薄切り肉"]
      - [add, "U:ボウル"]  # the beef is the topic of the first verb only; the object of this add is omitted and not filled in
      - [add, "A:酒", "A:しょうゆ", "F:片栗粉"]  # named group 下味 expands to its members in list order
      - [knead, "S:よく"]
      - [trim, "F:ピーマン"]  # what is removed (ヘタ, 種) is not coded, as the 種 of puripuri-1
      - [cut]
      - [cut, "F:たけのこ|ゆでたけのこ"]  # parallel construction with elided verb: one task per food (rule 4)
      - [cut, "F:しょうが"]
    dropped: [not-procedure]  # the heading fused by a full-width space
  - n: 2
    tasks:
      - [add, "U:器", "A:オイスターソース", "A:しょうゆ", "A:砂糖", "A:水"]  # 合わせ調味料 (header line + ├/└ items) expands
      - [mix, "S:よく"]
    dropped: [not-procedure]  # heading fused with no separator
  - n: 3
    tasks:
      - [heat, "E:フライパン", "A:サラダ油", "C:medium"]
      - [add, "F:@1|牛肉|牛もも薄切り肉"]
      - [mix, "T:菜箸"]
      - [stir_fry]
      - [transfer]  # state clause (色が変わったら) gives no task; いったん is a sequence word
    dropped: [not-procedure, comment]  # heading; the POINT line is a chef's explanation
  - n: 4
    tasks:
      - [add, "E:フライパン", "F:@3", "F:しょうが"]  # a container named with a reference: its own code plus @3 (rule 10)
      - [stir_fry, "C:low"]
      - [add, "F:ピーマン", "F:たけのこ|ゆでたけのこ"]
      - [stir_fry, "C:high", "S:手早く"]
      - [add, "F:牛肉|牛もも薄切り肉"]
      - [pour, "F:@2"]
      - [mix]
      - [pour, "A:ごま油"]
      - [transfer, "U:器"]
    dropped: [not-procedure]
