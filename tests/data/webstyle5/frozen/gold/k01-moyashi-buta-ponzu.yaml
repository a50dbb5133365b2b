# Gold for k01-moyashi-buta-ponzu.txt (webstyle5, writer k: video-recipe / curation site; written and annotated blind
# from the spec; CC0-1.0). Steps are blocks separated by blank lines; each line of a block ends a sentence.
id: k01-moyashi-buta-ponzu
recipe: k01-moyashi-buta-ponzu.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:ニラ"]
  - n: 2
    tasks:
      - [sprinkle, "F:豚こま切れ肉|豚肉", "A:塩こしょう", "F:片栗粉"]   # the meat is the destination food (rule 5)
    dropped: [comment]            # ポイント line
  - n: 3
    tasks:
      - [add, "U:ボウル|ボール", "A:ポン酢しょうゆ|ポン酢", "A:砂糖", "F:すりおろしにんにく|にんにく"]   # group （A）; grated garlic is F (NOTES 14)
      - [mix]
  - n: 4
    tasks:
      - [add, "E:フライパン", "A:ごま油"]   # 油をひく is add (section 3)
      - [heat, "C:medium"]
      - [stir_fry, "F:@2"]
  - n: 5
    tasks:
      # colour-change clause: state (rule 2b)
      - [add, "F:もやし", "F:ニラ"]
      - [stir_fry, "C:high", "S:1分", "S:さっと"]
  - n: 6
    tasks:
      - [pour, "F:@3"]
      - [mix]                      # the coat-it-all temporal clause is an operation (絡める, rule 3), not a restatement of the pour
      - [heat_off]
  - n: 7
    tasks:
      - [transfer, "U:器"]
      - [sprinkle, "F:白いりごま"]   # optional clause inside a sentence with another action: kept (rule 8)
