# Gold for m05-kenchin.html (webstyle11, writer m: a meal-kit instruction card; written and annotated blind from the
# spec; CC0-1.0). HTML with JSON-LD, HowToSteps with `position` and `text`; a group header 「【A】」 inside
# recipeIngredient (the bag A) named 「Aの根菜」; the HTML body (the bag table) is not annotated.
id: m05-kenchin
recipe: m05-kenchin.html
steps:
  - n: 1
    tasks:
      - [marinate, "F:ごぼう", "A:水", "S:さっと"]   # さらす; 水に: a destination
      - [drain, "U:ザル"]             # ザルにあげる
    dropped: [comment]                # カット済みです: information
  - n: 2
    tasks:
      - [wrap, "F:木綿豆腐|豆腐", "T:キッチンペーパー"]   # 包む
      - [rest, "S:5分"]               # 置く with a duration
      - [drain]                       # ? 水切りする read as drain (rule 15, webstyle10 NOTES 9)
  - n: 3
    tasks:
      - [add, "E:鍋", "A:ごま油"]
      - [heat, "C:medium"]
      - [stir_fry, "F:大根|大根（カット済み）", "F:にんじん|にんじん（カット済み）", "F:ごぼう|ごぼう（カット済み）"]   # ? 「Aの根菜」: the group's members (section 2), 根菜 naming them
  - n: 4
    tasks:
      - [crush, "F:豆腐|木綿豆腐"]    # ? くずし入れる: a 〜入れる compound takes the first verb (rule 4), くずす read as crush (webstyle10 NOTES 9); 油が回ったら: a state
      - [stir_fry]                    # さらに: not S
  - n: 5
    tasks:
      - [add, "A:水", "A:だしパック|だしパック（白袋）"]   # ? a stock bag typed A (stocks)
      - [boil]                        # 煮立ったら
      - [skim]
      - [simmer, "C:low", "S:10分"]
  - n: 6
    tasks:
      - [transfer, "A:だしパック"]    # 取り出す
      - [add, "A:合わせ調味料|合わせ調味料（赤袋）"]
      - [season]                      # 味を調える
  - n: 7
    tasks:
      - [transfer, "U:お椀|椀"]
      - [sprinkle, "F:ねぎ|ねぎ 小口切り（緑袋）"]   # the bracket gives no codes
  - n: 8
    excluded: comment                 # ? a ※ safety note (rule 8)
