# Gold for m3-kinoko-marinade.json (webstyle14, writer m: a 作り置き / meal-prep blogger; written and annotated blind
# from the spec; CC0-1.0). JSON-LD whose recipeIngredient is ONE string with a line per ingredient (a 【マリネ液】 header
# line among them), and whose recipeInstructions are HowToSections with `itemListElement` of plain STRINGS (not
# HowToSteps): each string is a step, numbered 1-7 across the sections; section names are titles (NOTES 7).
id: m3-kinoko-marinade
recipe: m3-kinoko-marinade.json
steps:
  - n: 1
    tasks:
      - [trim, "F:しめじ", "F:まいたけ"]   # ? 石づきを取って: one topic of two foods, one task (webstyle13 NOTES 22)
      - [cut]                         # 小房に分け (listed cut)
      - [cut, "F:エリンギ"]           # 長さを半分に切って
      - [cut]                         # 薄切りにする
  - n: 2
    tasks:
      - [cut, "F:にんにく"]
  - n: 3
    tasks:
      - [add, "U:耐熱ボウル|ボウル", "F:きのこ", "F:にんにく"]
      - [cover, "U:ラップ", "S:ふんわり"]   # ラップをする
      - [microwave, "S:4分"]          # 600W: power, not S (rule 7)
  - n: 4
    tasks:
      - [wipe, "T:キッチンペーパー", "S:軽く"]   # ? 吸い取る: the first verb has no row; blotting with paper read as wipe (rule 15); 出てきた水分: what it removes
    dropped: [comment]                # ※ advice
  - n: 5
    tasks:
      - [mix, "A:オリーブオイル", "A:酢", "A:はちみつ", "A:塩", "A:粗挽き黒こしょう"]   # マリネ液の材料: the group's members
      - [add, "F:きのこ"]             # 熱いうちの: not a code
      - [mix]                         # 和える
  - n: 6
    tasks:
      - [add, "U:保存容器"]           # 入れる
      - [rest, "E:冷蔵庫", "S:1時間以上|1時間"]   # なじませる (listed rest); a minimum with the bare duration as alternative (webstyle13 NOTES 24)
  - n: 7
    tasks:
      - [sprinkle, "A:乾燥パセリ"]    # ? 食べるときに: a time phrase, the instruction is kept; a dried herb is A (section 1)
    dropped: [comment]                # storage note
