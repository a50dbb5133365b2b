# Gold for r4-nanohana-karashiae.txt (webstyle14, writer r: a 割烹 head chef's kitchen notes; written and annotated
# blind from the spec; CC0-1.0). Recipe data, steps ①…⑦, mark ◎.
id: r4-nanohana-karashiae
recipe: r4-nanohana-karashiae.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:菜の花"]             # 切り落とす (rule 4); 根元を: not coded
      - [marinate, "A:冷水", "S:10分"]   # 浸ける (漬ける / 浸す); シャキッとさせる: no row
  - n: 2
    tasks:
      - [boil, "E:鍋", "A:湯"]        # 沸かす; たっぷり: not S
      - [add, "A:塩"]
    dropped: [comment]                # a guide to the amount
  - n: 3
    tasks:
      - [add, "F:菜の花"]             # 茎から: not coded
      - [parboil, "S:40秒"]           # 沈める has no row
  - n: 4
    tasks:
      - [transfer, "A:冷水"]          # ? 冷水に取る: 取る into something; 色止めする: no row; すぐ: not S
      - [drain, "S:しっかり"]         # 絞る
  - n: 5
    tasks:
      - [cut]                         # 揃える has no row
      - [drain, "S:軽く"]             # 絞る; もう一度: not S
  - n: 6
    tasks:
      - [add, "U:ボウル", "A:だし", "A:薄口醤油", "A:みりん", "A:練り辛子"]   # ? ◎ members; 練り辛子 read as a spice like wasabi (A), not a paste like 梅肉
      - [mix]
      - [add, "F:菜の花"]
      - [mix]                         # 和える
  - n: 7
    tasks:
      - [transfer, "U:器"]
      - [pour, "F:地", "U:ボウル"]    # ? ボウルに残った地: 残る has no row, its U stays in the clause of the pour's object; 少量: a quantity
    dropped: [comment]                # 注: a reason
