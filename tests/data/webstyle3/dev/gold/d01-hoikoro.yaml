# Gold for d01-hoikoro.txt (batch B, written and annotated blind from the spec by helper H8; CC0-1.0).
id: d01-hoikoro
recipe: d01-hoikoro.txt
steps:
  - n: 1
    tasks:
      - [trim, "F:キャベツ"]
      - [cut]
      - [trim, "F:ピーマン"]
      - [cut]
      - [cut, "F:長ねぎ"]   # parallel construction with an elided verb: one task per food (rule 4)
      - [cut, "F:にんにく"]
    dropped: [not-procedure]  # heading fused by a space (rule 9)
  - n: 2
    tasks:
      - [cut, "F:豚肉|豚バラ薄切り肉"]
      - [sprinkle, "F:片栗粉"]
      - [mix, "U:ボウル", "A:甜麺醤", "A:酒", "A:しょうゆ", "A:砂糖", "A:豆板醤"]  # group A (tree-marked items) in list order
  - n: 3
    tasks:
      - [add, "E:フライパン", "A:ごま油", "F:にんにく"]
      - [heat, "C:low"]
      # the aroma clause is a state clause (rule 2b): no task
      - [transfer, "F:豚肉|豚バラ薄切り肉"]  # spread-and-put-in compound takes the first verb (rule 4)
      - [stir_fry, "C:medium"]
    dropped: [not-procedure]
  - n: 4
    tasks:
      # colour-change clause: state, its food not coded
      - [add, "F:キャベツ", "F:ピーマン", "F:長ねぎ"]
      - [stir_fry, "C:high", "S:さっと"]
  - n: 5
    tasks:
      # wilting clause: state, its adverb not coded (rule 11)
      - [pour, "A:甜麺醤", "A:酒", "A:しょうゆ", "A:砂糖", "A:豆板醤"]
      - [mix, "T:フライ返し", "S:手早く"]
      - [transfer, "U:器"]
    dropped: [not-procedure]
