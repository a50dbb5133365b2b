# Gold for s05-kenchinjiru.json (webstyle5, writer s: a city's 食育 page; written and annotated blind from the spec;
# CC0-1.0). A schema.org Recipe as JSON-LD: one step per HowToStep, numbered from 1 (NOTES 1); the letter `A ` opens
# the group A in recipeIngredient.
id: s05-kenchinjiru
recipe: s05-kenchinjiru.json
steps:
  - n: 1
    tasks:
      - [cut, "F:大根", "F:にんじん"]
      - [cut, "F:ごぼう"]          # ? ささがきにする read as cut (NOTES 9)
      - [marinate, "A:水"]
      - [peel, "F:里いも"]
      - [cut]
  - n: 2
    tasks:
      - [parboil, "F:こんにゃく"]  # 下ゆでする
      - [cut]
      - [wrap, "F:豆腐|木綿豆腐", "T:キッチンペーパー"]   # paper that holds or blots is T (section 1)
      - [rest, "S:10分"]           # 置く with a duration (rule 11)
      - [drain]
  - n: 3
    tasks:
      - [heat, "E:鍋", "A:ごま油"]
      - [crush, "F:豆腐|木綿豆腐"] # ? くずす (break up by hand) read as the crush operation (rule 15); 大きめに is size
      - [add]
      - [stir_fry]
  - n: 4
    tasks:
      # becomes-crumbly clause: state
      - [add, "F:ごぼう", "F:大根", "F:にんじん", "F:里いも", "F:こんにゃく"]
      - [stir_fry]                 # さらに: sequence
  - n: 5
    tasks:
      # the oil-coats clause is a state clause
      - [add, "A:だし汁"]
      - [boil]
      - [skim]
      - [simmer, "C:low", "S:15分"]   # until-soft clause: state
  - n: 6
    tasks:
      - [season, "A:しょうゆ", "A:酒", "A:塩"]   # group A
      - [cut, "F:長ねぎ"]          # relative clause 小口切りにした長ねぎ (rule 12)
      - [add, "F:長ねぎ"]
      - [boil]                     # ひと煮立ちさせる
  - n: 7
    tasks:
      - [transfer, "U:器"]
    dropped: [comment]             # 〜がおすすめです
