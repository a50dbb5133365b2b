# Gold for g07-zunda-mochi.txt (webstyle9, writer g: a local government's 郷土料理 page; written and annotated blind
# from the spec; CC0-1.0). One step a line 「1.」; a mortar and pestle; an old-measure note as the last step.
id: g07-zunda-mochi
recipe: g07-zunda-mochi.txt
steps:
  - n: 1
    tasks:
      - [knead, "F:枝豆|枝豆（さやつき）", "A:塩|塩（ゆで用）"]   # 塩でもむ; さやごと: no code
      - [trim]                        # ? うぶ毛を取る: removing a part, read as trim
  - n: 2
    tasks:
      - [boil, "E:鍋", "A:湯"]        # 沸かす; たっぷりの: a quantity
      - [add, "F:枝豆|枝豆（さやつき）"]   # 塩がついたまま: a state
      - [parboil, "S:5分"]
  - n: 3
    tasks:
      - [drain, "U:ザル"]             # ザルにあげる
      - [rest]                        # 粗熱を取る
      - [transfer, "F:豆"]            # ? さやから豆を出す: 出す read as 取り出す (rule 15)
      - [peel]                        # 薄皮をむく
  - n: 4
    tasks:
      - [add, "U:すり鉢", "F:豆"]
      - [crush, "T:すりこぎ"]         # すりつぶす (webstyle8 NOTES 12); 粗めに: not S; ? すりこぎ typed T
    dropped: [conditional]            # 〜が好みなら…てもよい
  - n: 5
    tasks:
      - [add, "A:砂糖", "A:塩"]
      - [mix]                         # すり混ぜる
      - [add, "A:水", "S:少しずつ"]
      # ? かたさを調える: 調える without 味を is not season: no task
  - n: 6
    tasks:
      - [cut, "F:切りもち"]           # 半分に
      - [parboil, "A:湯", "S:3分"]    # ほど dropped; やわらかくする: no row
  - n: 7
    tasks:
      - [drain]                       # 湯を切る
      - [transfer, "U:器"]            # 盛る
      - [transfer, "F:ずんだ"]        # のせる; たっぷり: a quantity; the mixture as written
  - n: 8
    excluded: comment                 # 【昔の分量】 an old measure and the name's origin
