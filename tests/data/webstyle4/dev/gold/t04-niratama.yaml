# Gold for t04-niratama.txt (webstyle4, writer t: terse; written and annotated blind from the spec; CC0-1.0).
id: t04-niratama
recipe: t04-niratama.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:ニラ"]
  - n: 2
    tasks:
      - [crack, "U:ボウル|ボール", "F:卵"]   # crack-and-loosen compound: the first verb (rule 4)
      - [add, "A:鶏ガラスープの素", "A:砂糖", "A:水"]   # letter group A
      - [mix]
  - n: 3
    tasks:
      - [heat, "E:フライパン", "A:ごま油"]   # 半量 is a quantity
      - [stir_fry, "F:ニラ", "C:high", "S:さっと"]
      - [transfer]
  - n: 4
    tasks:
      - [add, "A:ごま油"]   # 残り is a quantity; 足す is add
      - [pour, "F:@2"]
  - n: 5
    tasks:
      - [mix, "S:大きく"]   # ? big strokes: a manner adverb (NOTES 13)
      # half-set clause: state
      - [add, "F:@3"]       # put-back-in compound is add
  - n: 6
    tasks:
      - [pour, "A:しょうゆ"]
      - [mix, "S:ざっと"]
      - [heat_off]
  - n: 7
    tasks:
      - [transfer, "U:器"]
