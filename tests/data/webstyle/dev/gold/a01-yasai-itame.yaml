# Gold for a01-yasai-itame.txt (written for this project, CC0-1.0; annotated blind from the spec).
id: a01-yasai-itame
recipe: a01-yasai-itame.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:キャベツ"]
      - [cut, "F:にんじん"]  # parallel construction, one task per food (rule 4)
      - [trim, "F:ピーマン"]  # the removed stem and seeds are not coded (as the seed in puripuri-1)
      - [cut]  # ? sentence-final cut style with the verb elided entirely: still a cut
  - n: 2
    tasks:
      - [wash, "F:もやし", "S:さっと"]  # ? noun + suru rinse verb taken as wash (rule 15)
      - [drain, "U:ザル", "S:しっかり"]  # ? colander idiom then the drain-water clause: the second restates the first (rule 2a), one drain
    dropped: [comment]  # the asterisk tip line
  - n: 3
    tasks:
      - [heat, "E:フライパン", "A:ごま油"]
      - [add, "F:豚肉|豚こま切れ肉"]
      - [stir_fry, "C:medium"]
      - [add, "F:にんじん", "F:ピーマン", "F:キャベツ"]  # colour-change clause is a state clause: its food is not coded
      - [stir_fry, "C:high", "S:手早く"]
    dropped: [comment]
  - n: 4
    tasks:
      - [add, "F:もやし"]
      - [stir_fry, "S:さっと"]
      - [add, "A:鶏ガラスープの素", "A:しょうゆ", "A:酒"]  # complemented operation (V'): the sentence names only the group A
      - [mix, "S:ざっと"]
      - [stir_fry, "S:30秒"]
  - n: 5
    tasks:
      - [season, "A:塩", "A:こしょう"]
    dropped: [comment]  # the asterisk tip line (advice after the fact)
