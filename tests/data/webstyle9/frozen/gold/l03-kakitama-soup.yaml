# Gold for l03-kakitama-soup.json (webstyle9, writer l: a live cooking-class stream, transcribed; written and
# annotated blind from the spec; CC0-1.0). JSON-LD, recipeInstructions a list of plain strings (caption lines), each
# one step; a correction that moves an action before the one just said (step 5).
id: l03-kakitama-soup
recipe: l03-kakitama-soup.json
steps:
  - n: 1
    tasks:
      - [cut, "F:ねぎ|長ねぎ"]        # 斜め薄切り
    dropped: [not-procedure]          # はい、では今日はかき玉スープです。
  - n: 2
    tasks:
      - [crack, "U:ボウル", "F:卵"]   # 割る
      - [mix, "T:菜箸", "S:しっかり"] # 溶く; ? 白身を切るように: a manner clause, 切る here is not an operation on food (no task)
  - n: 3
    tasks:
      - [add, "E:お鍋|鍋", "A:水", "A:鶏ガラスープの素"]
      - [heat, "C:medium"]
  - n: 4
    tasks:
      - [boil]                        # 沸いてきたら (沸く, rule 14; webstyle8 NOTES 12)
      - [season, "A:しょうゆ", "A:塩"]   # 味を調える
  - n: 5
    tasks:
      - [mix]                         # 混ぜながら
      - [add, "F:水溶き片栗粉", "S:少しずつ"]
      - [heat, "C:low"]               # ? 火は弱めておいてください、弱火です: one heat task with the level the correction names, in text order
  - n: 6
    tasks:
      # とろみがついたら: a state
      - [pour, "F:卵"]                # 回し入れる; 細く: a shape, not S
    dropped: [comment]                # ? すぐ触らないで、10秒くらい待って: a negation and 待つ (no row)
  - n: 7
    tasks:
      # 卵がふわっと浮いてきたら: a state
      - [mix, "T:お玉", "S:大きく", "S:1回"]   # ? 大きく as S; 1回だけ: a count
      - [heat_off]
  - n: 8
    tasks:
      - [add, "F:ねぎ|長ねぎ"]
      - [pour, "A:ごま油"]            # ? たらす as 垂らす pour (webstyle8 NOTES 12)
    dropped: [comment, comment]       # the question to the class and the answer
