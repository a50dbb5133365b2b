# Gold for h02-daikon-teba.txt (webstyle4, writer h: home cook; written and annotated blind from the spec; CC0-1.0).
id: h02-daikon-teba
recipe: h02-daikon-teba.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:大根"]
      - [peel]
      - [cut]
      - [cut, "F:しょうが"]   # ? a sentence that ends on the cut noun + に, verb elided: read as the cut verb (NOTES 9); 皮ごと is not coded
  - n: 2
    tasks:
      - [add, "E:鍋", "F:大根", "A:水"]   # the bracketed aside gives no codes (rule 1); かぶるくらい is a quantity
      - [heat]
      - [boil]
      - [parboil, "S:10分"]
      # the skewer clause is a state clause: its tool attaches to the next task, its adverb is not coded (rules 2b, 11)
      - [drain, "U:ザル", "T:竹串"]   # ?
  - n: 3
    tasks:
      - [wash, "E:鍋", "S:さっと"]
      - [heat, "A:ごま油", "C:medium"]
      - [bake, "F:手羽元|鶏手羽元"]   # 皮目 only locates: not coded
      # browned clause restates the bake just instructed (rule 2a)
      - [flip]
  - n: 4
    tasks:
      - [add, "A:水", "A:酒", "A:しょうゆ", "A:みりん", "A:砂糖", "F:しょうが", "F:@2|大根"]   # group A in list order, then the foods as written
      - [heat, "C:high"]
      - [boil]
      - [skim]
  - n: 5
    tasks:
      - [cover]   # the drop-lid verb is cover; the lid is not coded
      - [simmer, "C:low", "S:30分"]
    dropped: [comment]   # 〜と…なりません: advice, instructs nothing
  - n: 6
    tasks:
      - [add, "F:ゆで卵"]
      - [cover]   # lid off
      - [simmer, "C:medium", "S:10分"]
    dropped: [conditional, conditional]   # a judgement-dependent addition; its follow-on その場合は sentence (NOTES 6)
  - n: 7
    tasks:
      - [transfer, "U:器"]
      - [pour, "F:煮汁"]   # the recipe's own cooking liquid (section 1): F
    dropped: [reference]   # pointer with a recipe ID (rule 16)
