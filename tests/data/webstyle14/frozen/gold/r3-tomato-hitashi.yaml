# Gold for r3-tomato-hitashi.json (webstyle14, writer r: a 割烹 head chef's kitchen notes; written and annotated blind
# from the spec; CC0-1.0). JSON-LD whose recipeInstructions mix HowToStep and top-level HowToTip items: every item of
# the list is a step, in order (steps 3 and 8 are tips), and a tip's sentences are annotated like any other (NOTES 2).
id: r3-tomato-hitashi
recipe: r3-tomato-hitashi.json
steps:
  - n: 1
    tasks:
      - [trim, "F:トマト"]            # ヘタを取り
      - [cut]                         # ? 切り目を入れる: a cut (as 包丁を入れる); 浅く, 十字: the cut's depth and shape, not S
  - n: 2
    tasks:
      - [boil, "E:鍋", "A:湯"]        # 沸かす
      - [add, "F:トマト"]
      - [transfer, "A:氷水"]          # ? 皮がめくれてきたら: a state; 氷水に取る: 取る into something
  - n: 3
    excluded: comment                 # the tip (2 sentences: a guide and a reason)
  - n: 4
    tasks:
      - [peel]                        # 切り目から: not coded
      - [wipe]
  - n: 5
    tasks:
      - [add, "E:鍋", "A:だし", "A:薄口醤油", "A:みりん", "A:塩"]
      - [boil]                        # ひと煮立ちさせる
      - [season]                      # ? 濃いめに調える: 調える of a taste, as 味を調える
  - n: 6
    tasks:
      - [heat_off]
      - [add, "F:トマト"]
      - [rest]                        # 冷ます
  - n: 7
    tasks:
      - [transfer, "U:保存容器"]      # ? 粗熱が取れたら restates the 冷ます just before (rule 13): no task
      - [rest, "E:冷蔵庫", "S:3時間以上|3時間"]   # 冷やす; 味を含ませる: no row
  - n: 8
    excluded: comment                 # ? the tip: advice worded as an instruction (rule 8); 切る only in a temporal clause of it
  - n: 9
    tasks:
      - [transfer, "U:器", "F:トマト"]   # 盛る
      - [pour, "F:地"]                # ? 地を張る: 張る has no row, read as 注ぐ (rule 15); 地 is the recipe's own liquid (F)
      - [transfer, "F:大葉"]          # のせる; 大葉の千切り: a noun, no cut task
