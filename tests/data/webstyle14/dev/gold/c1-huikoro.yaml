# Gold for c1-huikoro.json (webstyle14, writer c: a retired 町中華 cook's home versions; written and annotated blind
# from the spec; CC0-1.0). JSON-LD; HowToSteps 1, 2, 3 and 5 carry an `itemListElement` of HowToDirection and HowToTip
# items instead of a `text`: the step's sentences are its items' texts in order, a tip's sentences are annotated like
# any other (NOTES 2).
id: c1-huikoro
recipe: c1-huikoro.json
steps:
  - n: 1
    tasks:
      - [cut, "F:豚バラ肉|豚バラ薄切り肉"]   # 5cm長さ: a size
      - [trim, "F:キャベツ"]          # 芯を取り: what a trim removes is not coded (NOTES 14)
      - [cut]                         # ざく切り; the topic キャベツ is coded once, on the chain's first task (NOTES 13)
    dropped: [comment, comment]       # ? the tip: 手でちぎってもいい is a permitted alternative in a tip (rule 8: advice in a note), then a boast
  - n: 2
    tasks:
      - [trim, "F:ピーマン"]          # 種を取って
      - [cut]                         # 乱切りにし
      - [cut, "F:長ねぎ"]             # parallel construction with the verb elided (rule 4)
      - [cut, "F:にんにく"]
      - [mix, "U:ボウル", "A:甜麺醤", "A:豆板醤", "A:醤油", "A:酒", "A:砂糖"]   # 合わせる; ◎ members
  - n: 3
    tasks:
      - [add, "E:フライパン", "A:サラダ油"]
      - [heat, "C:high"]
      - [add, "F:キャベツ", "F:ピーマン"]
      - [deep_fry, "S:30秒"]          # ? 油通しする: no row; read as a brief 揚げる (rule 15), 30秒ほど
      - [drain, "U:ザル"]             # ザルにあげる; すぐに: not S
    dropped: [comment, comment]       # the tip
  - n: 4
    tasks:
      - [heat, "E:フライパン", "A:サラダ油"]   # 同じ / 残りの: not codes
      - [transfer, "F:豚肉|豚バラ薄切り肉"]   # 広げ入れる: the first verb (rule 4), 広げる transfer
      - [bake, "C:medium"]
      - [add, "F:にんにく"]           # 脂が出てカリッとしてきたら: a state
      - [stir_fry]
  - n: 5
    tasks:
      - [add, "F:@2|合わせ調味料"]
      - [mix, "F:肉|豚バラ薄切り肉", "S:よく"]   # 絡める; 肉に: a food named as destination (rule 5)
      - [add, "F:@3|野菜"]            # 戻し入れる (rule 4)
      - [stir_fry, "E:鍋", "C:high", "S:一気に"]   # ? 鍋を振って: 振る is sprinkle, plainly another sense here, no task; its E/C/S attach to the next task (rule 5)
    dropped: [comment]                # the tip (advice; 返す only inside it)
  - n: 6
    tasks:
      - [heat_off]
      - [transfer, "U:器"]
    dropped: [comment]
