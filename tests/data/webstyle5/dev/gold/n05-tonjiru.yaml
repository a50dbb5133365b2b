# Gold for n05-tonjiru.txt (webstyle5, writer n: food blogger; written and annotated blind from the spec; CC0-1.0).
# Steps are blocks separated by blank lines; each line of a block ends a sentence.
id: n05-tonjiru
recipe: n05-tonjiru.txt
steps:
  - n: 1
    tasks:
      - [peel, "F:大根", "F:にんじん"]
      - [cut]
      - [wash, "F:ごぼう", "T:たわし"]
      - [cut]                      # ? ささがきにする: a cut style named as a noun with する, read as cut (NOTES 9)
      - [marinate, "A:水", "S:5分"]
      # ? アクを抜く (draw out bitterness) is not アクを取る: no task (NOTES 10)
  - n: 2
    tasks:
      - [cut, "F:こんにゃく", "T:スプーン"]   # ちぎる is cut
      - [parboil, "A:熱湯|湯", "S:2分"]
      - [cut, "F:豚バラ肉|豚バラ薄切り肉"]
      - [cut, "F:長ねぎ"]
  - n: 3
    tasks:
      - [heat, "E:鍋", "A:ごま油", "C:medium"]
      - [stir_fry, "F:豚バラ肉|豚バラ薄切り肉"]
      # colour-change clause: state
      - [add, "F:野菜", "F:こんにゃく"]   # ? 長ねぎ以外の野菜 coded as written, the excluded leek not coded (NOTES 15)
      - [stir_fry, "S:3分"]        # the oil-coats clause is a state clause
  - n: 4
    tasks:
      - [pour, "A:だし汁"]
      - [heat, "C:high"]
      - [boil]
      - [skim]
      - [heat, "C:medium"]
      - [cover]
      - [simmer, "S:15分"]         # until-soft clause: state
  - n: 5
    tasks:
      - [mix, "A:味噌"]            # 溶き入れる: the first verb (溶く, mix) decides (rule 4); 半量 is a quantity
      - [cut, "F:豆腐|木綿豆腐"]   # 〜ながら (rule 2); the hands are no tool code
      - [add]                      # ? the object of the ながら verb is coded once, on its first task (NOTES 11)
      - [simmer, "S:5分"]
  - n: 6
    tasks:
      - [add, "F:長ねぎ"]
      - [mix, "A:味噌"]            # 残り: quantity (NOTES 12)
      - [heat_off]                 # ? 煮立つ直前で (just before boiling) is no temporal clause of boil: no boil task; the aside gives nothing
    dropped: [no-cooking]          # a sentence of tasting only (rule 8)
  - n: 7
    tasks:
      - [transfer, "U:お椀|椀"]
      - [sprinkle, "A:七味唐辛子"] # optional clause kept (rule 8); chilli is A
    dropped: [comment]             # ★ closing remark
