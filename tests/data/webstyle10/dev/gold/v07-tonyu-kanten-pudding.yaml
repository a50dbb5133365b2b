# Gold for v07-tonyu-kanten-pudding.txt (webstyle10, writer v: an allergy-friendly recipe site; written and annotated
# blind from the spec; CC0-1.0). Group 【A】 named by its mark; the syrup is called 黒みつ (no group of that name).
id: v07-tonyu-kanten-pudding
recipe: v07-tonyu-kanten-pudding.txt
steps:
  - n: 1
    tasks:
      - [add, "E:鍋", "A:水", "F:粉寒天"]   # ? 粉寒天 (a gelling powder) typed F like a starch
      - [mix, "S:よく"]
      - [heat, "C:medium"]            # 中火にかける
  - n: 2
    tasks:
      - [mix]                         # 混ぜながら (rule 2)
      - [boil]                        # 沸騰させる
      - [heat, "C:low"]               # 弱火にする
      - [simmer, "S:2分"]
      - [dissolve, "F:寒天|粉寒天", "S:完全に"]   # 溶かす
    dropped: [comment]                # a hypothetical (〜と…なります)
  - n: 3
    tasks:
      - [add, "A:てんさい糖"]
      - [dissolve]
  - n: 4
    tasks:
      - [add, "F:豆乳|無調整豆乳", "S:少しずつ"]
      - [mix]                         # そのつど: not S
    dropped: [comment]                # ? 室温に戻しておくと…: advice in a hypothetical 〜と (戻す not coded)
  - n: 5
    tasks:
      - [heat, "E:鍋", "C:low"]       # 弱火にかける
      - [heat_off]                    # ふつふつとしてきたら: a state
    dropped: [comment]                # a negated instruction
  - n: 6
    tasks:
      - [drain, "U:茶こし"]           # 漉しながら (rule 2); ? 茶こし typed U like ザル
      - [pour, "U:器"]                # 注ぐ
  - n: 7
    tasks:
      - [rest]                        # 粗熱が取れたら (rule 3)
      - [rest, "E:冷蔵庫", "S:1時間"] # 冷やし固める (rule 4: the first verb 冷やす)
  - n: 8
    tasks:
      - [add, "E:小鍋|鍋", "A:黒砂糖", "A:水|水（黒みつ用）"]   # A
      - [heat, "C:medium"]
      - [simmer, "S:3分"]             # 煮詰める; とろみがつくまで: a state; 作る has no row
  - n: 9
    tasks:
      - [rest, "F:黒みつ"]            # ? 冷ました黒みつ: a relative clause (rule 12), not restating (simmer before it); 黒みつ typed F as the recipe's own intermediate product, though syrups are A
      - [pour, "F:黒みつ", "F:プリン"]   # かける; プリンに: a destination (rule 5); いただく has no row
  - n: 10
    excluded: conditional             # 〜方は…使うこともできます: an alternative
