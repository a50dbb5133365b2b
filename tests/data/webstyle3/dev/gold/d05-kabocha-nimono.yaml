# Gold for d05-kabocha-nimono.txt (batch B, written and annotated blind from the spec by helper H8; CC0-1.0).
id: d05-kabocha-nimono
recipe: d05-kabocha-nimono.txt
steps:
  - n: 1
    tasks:
      - [trim, "F:かぼちゃ", "T:スプーン"]
      - [cut]
  - n: 2
    tasks:
      - [transfer, "E:鍋", "F:かぼちゃ"]
      - [pour, "A:だし汁", "A:砂糖", "A:みりん", "A:しょうゆ"]
      - [heat, "C:medium"]
  - n: 3
    tasks:
      - [boil]
      - [cover]               # drop-lid: cover; the lid itself is no code
      - [simmer, "C:low", "S:12分"]
  - n: 4
    tasks:
      - [heat_off, "T:竹串"]  # skewer in the state clause attaches to the next task; its adverb is not coded (rules 2b, 11)
      - [rest]
      # the let-it-absorb verb is not in the table: no task
    dropped: [comment]
  - n: 5
    tasks:
      - [transfer, "U:器"]
      - [pour, "F:煮汁"]
