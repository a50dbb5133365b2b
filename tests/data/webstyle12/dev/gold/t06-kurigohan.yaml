# Gold for t06-kurigohan.html (webstyle12, writer t: a temple / 精進料理 blog; written and annotated blind from the
# spec; CC0-1.0). An older page with schema.org microdata (itemscope itemtype Recipe; one itemprop="recipeInstructions"
# per <li>, each a step) and no JSON-LD; &nbsp; between name and quantity; comments and footer not annotated.
id: t06-kurigohan
recipe: t06-kurigohan.html
steps:
  - n: 1
    tasks:
      - [marinate, "F:栗", "A:熱湯"]  # 浸す; たっぷり not S
      - [rest, "S:三十分|30分"]       # 置く with a duration (rule 11); 柔らかくする has no row
  - n: 2
    tasks:
      - [peel, "T:包丁"]              # 剥く; 鬼皮と渋皮: the skins peeled, not foods
      - [marinate, "A:水", "S:十五分|15分"]   # さらす; アクを抜く has no row (webstyle11 NOTES 16)
    dropped: [comment]
  - n: 3
    tasks:
      - [wash, "F:米"]                # 研ぐ
      - [drain, "U:ザル"]             # ザルにあげる
      - [rest, "S:三十分|30分"]
  - n: 4
    tasks:
      - [add, "E:土鍋", "F:米", "A:水"]
      - [transfer, "F:昆布"]          # のせる
      - [marinate, "S:三十分|30分"]   # ? 浸水させる read as 浸す (rule 15)
  - n: 5
    tasks:
      - [add, "A:酒", "A:塩"]
      - [mix]                         # ? ひと混ぜする read as 混ぜる
      - [transfer, "F:栗"]            # 並べる
  - n: 6
    tasks:
      - [cover]
      - [heat, "C:medium"]
      - [boil]                        # 沸騰したら (rule 3)
      - [heat, "C:low"]
      - [simmer, "S:十三分|13分"]     # 炊く
  - n: 7
    tasks:
      - [heat_off]
      - [rest, "S:十分|10分"]         # 蒸らす; 十分 here ten minutes; そのまま not S
  - n: 8
    tasks:
      - [transfer, "F:昆布"]          # 取り出す
      - [mix, "T:しゃもじ", "S:さっくりと|さっくり"]   # 崩さぬよう: a negated purpose, its food not coded
  - n: 9
    tasks:
      - [transfer, "U:茶碗"]          # ? よそう read as 盛る (rule 15)
      - [sprinkle, "F:黒胡麻"]        # 散らす
    dropped: [comment]
