id: 15-tonjiru
recipe: 15-tonjiru.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:大根", "F:にんじん"]
  - n: 2
    tasks:
      - [cut, "F:ごぼう"]
      - [marinate, "A:水"]                       # さらす
      - [cut, "F:こんにゃく"]                    # ちぎる; 手 is not a code
  - n: 3
    tasks:
      - [cut, "F:豚肉|豚バラ薄切り肉"]
    # the unnumbered line belongs to step 3: two sentences of blog comment
    dropped: [comment, comment]
  - n: 4
    tasks:
      - [heat, "E:鍋", "A:ごま油"]
      - [stir_fry, "F:豚肉|豚バラ薄切り肉"]
      - [add, "F:@1", "F:@2"]                    # 色が変わったら is a state clause
      - [stir_fry]                              # 油がなじむまで: なじむ is a state verb (なじませる would be rest)
  - n: 5
    tasks:
      - [pour, "A:だし汁"]
      - [heat, "C:high"]
      - [boil]
      - [skim]
      - [simmer, "C:low", "S:15分"]
  - n: 6
    tasks:
      - [heat_off]
      - [mix, "A:味噌"]                          # 溶き入れる → 溶く (rule 4)
  - n: 7
    excluded: no-cooking                        # a step of only tasting (rule 8)
  - n: 8
    tasks:
      - [heat]                                  # 温める; もう一度 is a sequence word
      - [heat_off]                              # 沸騰直前で is a noun phrase, no boil task
      - [transfer, "U:器"]
      - [sprinkle, "F:小ねぎ"]
