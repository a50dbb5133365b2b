# Gold for a03-buta-kimchi.txt (written for this project, CC0-1.0; annotated blind from the spec).
id: a03-buta-kimchi
recipe: a03-buta-kimchi.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:豚肉|豚バラ薄切り肉"]
      - [cut, "F:ニラ"]  # parallel construction with the verb elided once (rule 4)
  - n: 2
    # one sentence: the note mark after the first clause does not end a sentence (rule 1)
    tasks:
      - [heat, "E:フライパン", "A:ごま油"]  # the bracketed alternative oil gives no codes
      - [stir_fry, "F:豚肉|豚バラ薄切り肉", "C:medium"]
      - [add, "F:キムチ|白菜キムチ"]
      - [stir_fry, "C:high"]
  - n: 3
    tasks:
      - [add, "F:ニラ", "A:しょうゆ", "A:みりん"]
      - [mix, "S:さっと"]
      - [heat_off]  # the right-away word is a sequence word, not S
  - n: 4
    tasks:
      - [transfer, "U:器"]
      - [sprinkle, "F:いりごま|白いりごま"]
    dropped: [comment]
  - n: 5
    excluded: conditional  # ? only action is optional (to-taste topping); the eat-while-breaking part is no operation
