# Gold for k04-kakitama-10.html (webstyle10, writer k: a staff-canteen recipe board; written and annotated blind
# from the spec; CC0-1.0). HTML with JSON-LD, recipeInstructions a list of plain strings; the body is not annotated.
id: k04-kakitama-10
recipe: k04-kakitama-10.html
steps:
  - n: 1
    tasks:
      - [cut, "F:長ねぎ"]             # 小口切り, the verb shared (rule 4)
      - [trim, "F:しいたけ|生しいたけ"]   # 石づきを取る
      - [cut]
  - n: 2
    tasks:
      - [crack, "U:ボウル", "F:卵"]   # 割りほぐす (rule 4)
      - [mix, "F:片栗粉", "A:水"]     # 溶く
  - n: 3
    tasks:
      - [add, "E:鍋", "A:だし"]
      - [heat, "C:medium"]            # 中火にかける
  - n: 4
    tasks:
      - [boil]                        # 沸騰したら
      - [season, "A:薄口しょうゆ", "A:塩", "A:酒"]   # 調味する
  - n: 5
    tasks:
      - [add, "F:水溶き片栗粉|片栗粉", "S:少しずつ"]
      - [mix, "T:お玉"]               # とろみをつける has no row
  - n: 6
    tasks:
      - [boil]                        # 沸騰させる; 再び: not S
      - [pour, "F:溶き卵|卵"]         # 細く: not S
    dropped: [comment]                # すぐには触らない: negated
  - n: 7
    tasks:
      - [heat_off]                    # 卵が浮いてきたら: a state
      - [sprinkle, "F:ねぎ|長ねぎ"]
  - n: 8
    tasks:
      - [transfer, "U:保温ジャー"]    # ? 保温ジャー typed U
    dropped: [comment]                # a serving temperature
  - n: 9
    tasks:
      - [mix, "F:片栗粉|水溶き片栗粉", "S:よく"]   # ? 混ぜ直す (rule 4: the first verb); 【注意】 a note label opening the sentence; kept as an instruction
