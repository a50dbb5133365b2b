# Gold for g05-ikameshi.txt (webstyle9, writer g: a local government's 郷土料理 page; written and annotated blind
# from the spec; CC0-1.0). Step numbers 「1)」; old measures 合 and カップ; an electric pressure-cooker variant as a
# step, and a source line.
id: g05-ikameshi
recipe: g05-ikameshi.txt
steps:
  - n: 1
    tasks:
      - [wash, "F:もち米"]
      - [marinate, "A:水", "S:一晩"]  # つける; たっぷりの: a quantity
  - n: 2
    tasks:
      # ? 足を引き抜く: 引き抜く has no row (neither verb is listed)
      - [trim, "F:いか|するめいか"]   # わたと軟骨を取り除く; いかは: the topic on the first task
      - [wash, "A:流水|水", "S:よく"] # 胴の中を: no code
  - n: 3
    tasks:
      - [cut, "F:足"]                 # 切り落とす (rule 4); ? 足は: the topic on the first task, a food word as written (no ingredient line of its own)
      - [trim]                        # ? しごき取る: しごく has no row, the second verb 取る (removing) decides (webstyle8 NOTES 12)
      - [cut]                         # 刻む; 細かく: not S
  - n: 4
    tasks:
      - [drain, "F:もち米"]           # 水気を切ったもち米: a relative clause (rule 12)
      - [cut, "F:足"]                 # ? 刻んだ足: a relative clause, a task again after the drain in between (rules 12, 13)
      - [mix, "F:もち米", "F:足"]
      # ? 詰める and (つまようじで) とめる have no row: no task; 7分目まで: a quantity
  - n: 5
    tasks:
      - [add, "E:鍋", "A:水", "A:しょうゆ", "A:砂糖", "A:酒", "A:みりん"]   # A: the group 【A】 (its liquid is called 煮汁 from then on, F)
      - [boil]                        # 煮立てる
      - [transfer, "F:いか|するめいか"]   # 並べ入れる (rule 4)
  - n: 6
    tasks:
      - [cover]                       # 落としぶたをする
      - [simmer, "C:low", "S:40分"]
      - [flip, "F:いか|するめいか", "S:2、3回|2~3回"]   # ? 2、3回: a count written with 、; 途中で: no code
      - [add, "A:水"]                 # ? 煮汁が少なければ水を足す: a condition inside a sentence with another action, kept (webstyle8 NOTES 5)
  - n: 7
    tasks:
      - [heat_off]
      - [rest]                        # 冷ます; 味をしみこませる: no row
  - n: 8
    tasks:
      - [cut]                         # 食べやすい厚さ: a size
      - [transfer, "U:器"]
      - [pour, "F:煮汁"]              # かける; the recipe's own 煮汁 is F
  - n: 9
    excluded: conditional             # ? 【電気圧力鍋の場合】: both sentences belong to the variant, the second too
  - n: 10
    excluded: comment                 # a source line (rule 16)
