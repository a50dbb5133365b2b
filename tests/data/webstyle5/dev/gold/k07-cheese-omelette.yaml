# Gold for k07-cheese-omelette.txt (webstyle5, writer k: video-recipe / curation site; written and annotated blind
# from the spec; CC0-1.0). Each line is a step; ① with no space after it.
id: k07-cheese-omelette
recipe: k07-cheese-omelette.txt
steps:
  - n: 1
    tasks:
      - [crack, "U:ボウル|ボール", "F:卵"]   # 割り入れる is crack (rule 4)
      - [add, "F:牛乳", "A:塩", "A:こしょう"]
      - [mix, "T:菜箸", "S:よく"]            # 溶きほぐす is mix
  - n: 2
    tasks:
      - [add, "E:フライパン", "A:バター"]
      - [heat, "C:medium"]
      - [dissolve, "A:バター"]     # intransitive temporal clause of a listed operation (rule 14); the heat came in between
      - [pour, "F:@1", "S:一気に"]
  - n: 3
    tasks:
      - [mix, "T:ゴムベラ|ヘラ", "S:大きく"]   # ? big strokes read as manner on a mix (NOTES 13)
      # half-set clause: state
      - [heat]                     # ? 火を弱める is heat (section 3), but names no heat level word: no C code
  - n: 4
    tasks:
      - [transfer, "F:ピザ用チーズ"]   # のせる; 手前半分に only locates
      # ? 折りたたむ (fold over) is in no row of section 3 and is no exact synonym of one (rule 15): no task
  - n: 5
    tasks:
      - [shape, "T:フライ返し"]    # 形を整えながら (rule 2)
      - [bake, "S:30秒"]
      - [transfer, "U:器"]
  - n: 6
    excluded: conditional          # the step's only action is optional (rule 8)
