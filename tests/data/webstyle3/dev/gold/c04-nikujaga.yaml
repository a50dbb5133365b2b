# Gold for c04-nikujaga.txt (batch A, written and annotated blind from the spec; CC0-1.0).
id: c04-nikujaga
recipe: c04-nikujaga.txt
steps:
  - n: 1
    tasks:
      - [peel, "F:じゃがいも"]
      - [cut]  # division into equal parts with the cut verb
      - [marinate, "A:水", "S:10分"]
      - [cut, "F:玉ねぎ"]  # parallel construction with an elided verb (rule 4)
      - [cut, "F:にんじん"]
    dropped: [not-procedure]  # step title fused with nothing (rule 9)
  - n: 2
    tasks:
      - [cut, "F:しらたき"]
      - [parboil, "A:熱湯|湯", "S:さっと"]
      - [drain, "U:ザル"]
      - [trim, "F:絹さや"]
    dropped: [not-procedure]  # step title fused by a full-width space
  - n: 3
    tasks:
      - [heat, "E:鍋", "A:サラダ油"]
      - [stir_fry, "F:牛肉|牛こま切れ肉", "C:medium"]
      - [add, "F:じゃがいも", "F:玉ねぎ", "F:にんじん"]
      - [stir_fry]  # the oil in the until-clause is in a state clause: not coded
    dropped: [not-procedure]  # step title on its own line
  - n: 4
    tasks:
      - [add, "A:だし汁", "A:酒", "A:砂糖", "A:みりん", "A:しょうゆ", "F:しらたき"]  # group by name (its materials), then the food
      - [heat, "C:high"]
      - [boil]
      - [skim]
      - [cover]  # ? drop-lid idiom taken as the lid verb; the bracketed alternative gives no codes (rule 1)
      - [simmer, "C:medium", "S:15分"]
    dropped: [not-procedure]  # step title on its own line
  - n: 5
    tasks:
      - [add, "T:竹串", "F:絹さや"]  # skewer of the state clause attaches to the next task; adverb inside the state clause not coded (rules 2b, 11)
      - [cover]  # lid off
      - [simmer]  # reduce; the half-volume clause is a state
  - n: 6
    tasks:
      - [heat_off]
      - [rest, "S:10分"]
      - [transfer, "U:器"]
    dropped: [comment, comment, conditional, conditional]  # the remark; ＊ note; the two-sentence alternative for pork (the second carries on the first's condition)
