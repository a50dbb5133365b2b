# Gold for c01-butakimuchi.txt (batch A, written and annotated blind from the spec; CC0-1.0).
id: c01-butakimuchi
recipe: c01-butakimuchi.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:豚肉|豚バラ薄切り肉"]
      - [cut, "F:玉ねぎ"]  # parallel construction with an elided verb: one task per food (rule 4)
      - [cut, "F:ニラ"]
  - n: 2
    tasks:
      - [mix, "U:器", "A:しょうゆ", "A:砂糖", "A:酒"]  # group A, in list order
  - n: 3
    tasks:
      - [heat, "E:フライパン", "A:ごま油"]
      - [stir_fry, "F:豚肉|豚バラ薄切り肉", "C:medium"]
      # colour-change clause: state, no task (rule 2b)
      - [add, "F:玉ねぎ"]
      - [stir_fry]  # until-soft clause is part of this one stir_fry
  - n: 4
    tasks:
      - [add, "F:キムチ|白菜キムチ"]
      - [stir_fry, "C:high", "S:さっと"]
      - [pour, "A:しょうゆ", "A:砂糖", "A:酒"]
    dropped: [conditional]  # ※ if there is too much juice...
  - n: 5
    tasks:
      - [add, "F:ニラ"]
      - [mix, "S:ざっと"]
      - [heat_off]
    dropped: [comment]
  - n: 6
    tasks:
      - [transfer, "U:器"]
      - [transfer, "F:卵黄"]  # optional clause inside a sentence with another action is kept (rule 8)
    dropped: [comment]
