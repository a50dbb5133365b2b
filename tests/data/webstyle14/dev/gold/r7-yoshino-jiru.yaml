# Gold for r7-yoshino-jiru.txt (webstyle14, writer r: a 割烹 head chef's kitchen notes; written and annotated blind from
# the spec; CC0-1.0). Recipe data, `1.`.
id: r7-yoshino-jiru
recipe: r7-yoshino-jiru.txt
steps:
  - n: 1
    tasks:
      - [trim, "F:ささみ|鶏ささみ"]   # 筋を取り
      - [cut]                         # そぎ切りにして (the topic coded once, NOTES 13)
      - [sprinkle, "A:塩"]            # ふる; 少々（分量外）: a quantity and an aside
  - n: 2
    tasks:
      - [sprinkle, "F:片栗粉", "S:薄く"]   # ? まぶす; 薄く of a coat is S
                                      # 余分な粉をはたく: はたく has no row
  - n: 3
    tasks:
      - [boil, "E:鍋", "A:湯"]
      - [add, "F:ささみ|鶏ささみ"]
      - [parboil, "S:1分"]            # 浮いてきたら: a state
      - [transfer, "A:冷水"]          # ? 冷水に取る
  - n: 4
    tasks:
      - [parboil, "F:三つ葉", "S:さっと"]   # 結び三つ葉にする: no row (結ぶ, webstyle13 NOTES 12)
  - n: 5
    tasks:
      - [heat, "E:鍋", "A:一番だし|だし"]   # 温める; 別の: not a code
      - [season, "A:塩", "A:薄口醤油"]   # ? 吸い地に調える: 調える of a taste, as 味を調える
  - n: 6
    tasks:
      - [transfer, "U:椀", "F:ささみ|鶏ささみ", "F:三つ葉"]   # 盛る; 椀 is a bowl (U, like お椀)
      - [pour, "F:吸い地", "S:静かに"]   # ? 張る: no row, read as 注ぐ (rule 15); 熱い: not a code; 吸い地 the recipe's own liquid
  - n: 7
    tasks:
      - [transfer, "F:へぎ柚子|柚子の皮"]   # ? 浮かべる: no row, the same sense as 乗せる / 置く on a surface (rule 15)
