# Gold for h01-butakyabetsu-miso.txt (webstyle4, writer h: home cook; written and annotated blind from the spec; CC0-1.0).
id: h01-butakyabetsu-miso
recipe: h01-butakyabetsu-miso.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:キャベツ"]            # parallel construction with an elided verb: one task per food (rule 4)
      - [trim, "F:ピーマン"]           # the seeds are not coded (NOTES 11)
      - [cut]
      - [cut, "F:にんにく"]
  - n: 2
    tasks:
      - [sprinkle, "F:豚肉|豚こま切れ肉", "F:片栗粉"]   # a food named as a destination is an F code (rule 5)
    dropped: [comment]
  - n: 3
    tasks:
      - [add, "U:器", "A:味噌", "A:砂糖", "A:酒", "A:しょうゆ"]   # group ☆, in list order
      - [mix, "S:よく"]
  - n: 4
    tasks:
      - [add, "E:フライパン", "A:サラダ油", "F:にんにく"]
      - [heat, "C:low"]
      # the aroma clause is a state clause (rule 2b): no task
      - [add, "F:豚肉|豚こま切れ肉"]
      - [stir_fry, "C:medium"]
  - n: 5
    tasks:
      # colour-change clause: state, its food not coded
      - [add, "F:キャベツ", "F:ピーマン"]
      - [stir_fry, "C:high", "S:さっと"]
    dropped: [comment]   # advice line (〜がおすすめ)
  - n: 6
    tasks:
      - [pour, "A:味噌", "A:砂糖", "A:酒", "A:しょうゆ"]   # the group named again after it was mixed: every member (NOTES 14)
      - [mix]
      - [heat_off]
      - [transfer, "U:器"]   # the 完成 ending is part of a sentence with actions: kept
