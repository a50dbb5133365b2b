# Gold for m04-kanitama.txt (webstyle4, writer m: recipe media; written and annotated blind from the spec; CC0-1.0).
# Steps are blocks separated by blank lines; each line of a block ends a sentence.
id: m04-kanitama
recipe: m04-kanitama.txt
steps:
  - n: 1
    tasks:
      - [mix, "F:かに風味かまぼこ"]   # ? the loosen verb (ほぐす) is listed under mix, here in its shred-apart sense
      - [cut, "F:長ねぎ"]             # elided verb, parallel construction (rule 4)
      - [cut, "F:しいたけ"]           # cut-off compound; 石づき not coded
      - [cut]
  - n: 2
    tasks:
      - [mix, "U:ボウル|ボール", "F:卵"]   # 溶きほぐす is listed under mix
      - [add, "F:@1", "A:塩", "A:こしょう"]
      - [mix]
  - n: 3
    tasks:
      - [add, "E:小鍋|鍋", "A:水", "A:鶏ガラスープの素", "A:しょうゆ", "A:砂糖", "A:酢", "F:片栗粉", "F:グリンピース"]   # group by its name, list order
      - [mix, "S:よく"]
      - [heat, "C:medium"]
      - [mix]
      - [boil]
      # thickened clause: state
      - [heat_off]
  - n: 4
    tasks:
      - [heat, "E:フライパン", "A:サラダ油", "C:high"]
      - [pour, "F:@2", "S:一気に"]
      - [mix, "T:菜箸", "S:大きく"]   # ? big strokes: a manner adverb on the mix, not the size of a cut (NOTES 13)
      # half-set clause: state
      - [heat, "C:low"]
      - [shape]
    dropped: [comment]   # POINT line
  - n: 5
    tasks:
      - [bake]   # ? browned clause after another operation (shape) is a task again (rules 13, 14)
      - [flip, "T:フライ返し"]
      - [bake, "S:1分"]
  - n: 6
    tasks:
      - [transfer, "U:器"]
      - [heat, "F:@3|あん"]   # 温め直す is heat (rule 15); a food named with a reference is one code (rule 10)
      - [pour]
