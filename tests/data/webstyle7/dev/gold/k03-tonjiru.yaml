# Gold for k03-tonjiru.txt (webstyle7, writer k: recipe-video site captions; written and annotated blind from the
# spec; CC0-1.0). One step a line.
id: k03-tonjiru
recipe: k03-tonjiru.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:大根", "F:にんじん"]   # one verb, two objects: one task
  - n: 2
    tasks:
      - [cut, "F:ごぼう"]           # ? ささがきにする: a cut style not listed by name (as puripuri-3)
      - [marinate, "A:水", "S:3分"] # さらす
      - [drain]
  - n: 3
    tasks:
      - [cut, "F:こんにゃく", "T:スプーン"]   # ちぎる
      - [parboil]                   # 下茹でする
  - n: 4
    tasks:
      - [cut, "F:長ねぎ"]           # parallel construction, elided verb (rule 4)
      - [cut, "F:豚バラ肉|豚バラ薄切り肉|豚肉"]
  - n: 5
    tasks:
      - [add, "E:鍋", "A:ごま油"]
      - [heat, "C:medium"]
      - [stir_fry, "F:豚バラ肉|豚バラ薄切り肉|豚肉"]
  - n: 6
    tasks:
      # 肉の色が変わったら: a state clause (rule 2b), its food not coded
      - [add, "F:@1", "F:@2", "F:@3"]   # ? a range of references, each step's result (webstyle6 NOTES 15)
      - [stir_fry, "S:2分"]         # 炒め合わせる; ほど dropped
  - n: 7
    tasks:
      - [add, "A:水", "A:和風だしの素|だしの素"]
      - [boil]                      # 沸騰したら (rule 3)
      - [skim]
  - n: 8
    tasks:
      - [cover]
      - [simmer, "C:low", "S:15分"]
  - n: 9
    tasks:
      - [heat_off]
      - [mix, "A:みそ"]             # ? 溶き入れる: the first verb decides (webstyle6 NOTES 10)
      - [add, "F:長ねぎ"]
  - n: 10
    tasks:
      - [heat, "C:medium"]          # 中火にかける; 再び: sequence word
      # ? 煮立つ直前で: a point in time, not a boil performed (NOTES 9 "not performed now")
      - [heat_off]
  - n: 11
    tasks:
      - [transfer, "U:器"]
      - [sprinkle, "A:七味唐辛子"]  # an optional clause in a sentence with another action is kept (rule 8)
    dropped: [comment]              # コツ line; 煮立たせない is negated
