# Gold for c05-teppan-yakisoba.txt (webstyle8, writer c: an outdoor/camp cook's blog; written and annotated blind
# from the spec; CC0-1.0). One step a line numbered 「1)」; バーナー and 鉄板 typed E (a heater, a griddle).
id: c05-teppan-yakisoba
recipe: c05-teppan-yakisoba.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:キャベツ"]           # ざく切り, verb elided (rule 4)
      - [cut, "F:豚こま"]             # ? デカけりゃ: a condition inside a sentence with another action, kept (rule 8)
  - n: 2
    tasks:
      - [knead, "F:麺|焼きそば麺", "S:軽く"]   # もむ; 袋のまま: a state
      - [mix]                         # ? ほぐす (separating noodles) as listed (webstyle7 NOTES 11b)
  - n: 3
    tasks:
      - [heat, "E:バーナー", "C:medium"]   # 中火にする
      - [heat, "E:鉄板"]              # 熱する
      - [add, "A:油|サラダ油"]        # 油をひく
      - [stir_fry, "F:豚こま"]
  - n: 4
    tasks:
      # 肉の色が変わったら: a state clause
      - [add, "F:キャベツ", "F:もやし"]
      - [stir_fry, "C:high", "S:ガッと"]   # ? ガッと: a manner adverb (as 一気に)
  - n: 5
    tasks:
      - [transfer, "F:野菜"]          # 寄せる; a collective word as written
      - [transfer, "F:麺|焼きそば麺"] # 置く with only a place (rule 11)
      - [pour, "A:水"]                # かける
      - [cover]
      - [bake, "S:1分"]               # ? 蒸し焼き。: the verb left out (webstyle7 NOTES 12)
  - n: 6
    tasks:
      - [cover]                       # ふた取る
      - [mix, "F:麺|焼きそば麺"]      # ほぐしながら
      - [mix]                         # 混ぜ合わせる; 全部: a quantity
      - [pour, "A:ソース|付属のソース"]   # 回しかける
      - [stir_fry]                    # 炒め合わせる
  - n: 7
    tasks:
      - [transfer, "U:皿"]
      - [serve, "F:青のり", "F:紅しょうが"]   # トッピングする
    dropped: [comment]
