# Gold for c03-foil-salmon.txt (webstyle8, writer c: an outdoor/camp cook's blog; written and annotated blind from
# the spec; CC0-1.0). One step a line; omitted particles; 熾火 (embers) typed E, a heater.
id: c03-foil-salmon
recipe: c03-foil-salmon.txt
steps:
  - n: 1
    tasks:
      - [sprinkle, "F:鮭|生鮭", "A:塩", "A:こしょう"]   # 鮭に: a food as destination (rule 5)
      - [rest, "S:10分"]
      - [wipe, "T:キッチンペーパー"]  # 水気: removed, not coded; 出てきた: no row
  - n: 2
    tasks:
      - [cut, "F:しめじ"]             # 切り落とす: compound, first verb 切る (rule 4); 石づき: a part
      - [mix]                         # ? ほぐす (separating mushrooms) as listed (webstyle7 NOTES 11b)
      - [cut, "F:玉ねぎ"]             # 薄切り, verb elided (rule 4)
  - n: 3
    tasks:
      - [transfer, "U:アルミホイル"]  # 重ねる; a sheet that wraps is U; 2枚: a quantity
      - [transfer]                    # 広げる
      - [transfer, "F:玉ねぎ"]        # 敷く (things)
      - [transfer, "F:鮭|生鮭"]       # 乗っける (rule 15)
      - [transfer, "F:しめじ", "A:バター"]   # ? 上に。 with the verb elided: a parallel construction of 乗せる
  - n: 4
    tasks:
      - [wrap, "U:ホイル|アルミホイル"]   # ねじる has no row
      - [transfer, "E:熾火"]          # ? 乗せる; 熾火 typed E (a heater)
      - [bake, "S:15分"]
  - n: 5
    excluded: comment                 # 〜といい感じ: advice (rule 8)
  - n: 6
    tasks:
      # ? ホイル開けて: 開ける has no row here (not a lid); its U word attaches to the next task (rule 5)
      - [drain, "U:ホイル|アルミホイル", "F:レモン"]   # ? 絞る (squeezing a lemon) as the listed row (webstyle7 NOTES 11b)
      - [pour, "A:ポン酢"]            # かける; 食え: eating, no task
