# Gold for g04-imomochi.txt (webstyle9, writer g: a local government's 郷土料理 page; written and annotated blind
# from the spec; CC0-1.0). One step a line 「1.」; two ※ steps at the end (an old measure, a freezing option).
id: g04-imomochi
recipe: g04-imomochi.txt
steps:
  - n: 1
    tasks:
      - [peel, "F:じゃがいも"]
      - [cut]                         # 4つに
      - [parboil, "A:水"]             # ? 水からゆでる: starting in cold water, 水 coded on the boil
  - n: 2
    tasks:
      # やわらかくなったら: a state
      - [drain]                       # 湯を切る
      - [heat, "E:鍋", "C:low"]       # 弱火にかける; 水分をとばす: no row (as q06)
  - n: 3
    tasks:
      - [crush, "T:マッシャー"]       # つぶす; 熱いうちに: a state
      - [add, "F:片栗粉", "A:塩"]
      - [knead, "S:よく"]             # 練る; なめらかになるまで: a state
  - n: 4
    tasks:
      - [shape]                       # まとめる; 8等分して: no row (as e04); sizes not coded
  - n: 5
    tasks:
      - [dissolve, "E:フライパン", "A:バター"]
      - [bake, "C:medium"]            # 両面に焼き色がつくまで: a state
  - n: 6
    tasks:
      - [add, "E:小鍋|鍋", "A:砂糖", "A:しょうゆ", "A:みりん"]   # 別の: no code
      - [boil]                        # 煮立てる; たれを作る: 作る has no row
  - n: 7
    tasks:
      - [bake, "F:いももち"]          # ? 焼けたいももち: a relative clause, a task again after the boil in between (rules 12, 13)
      - [mix, "F:いももち", "F:たれ"] # からめる (絡める); いももちに: a food as destination (rule 5)
      - [transfer, "U:皿"]
  - n: 8
    excluded: comment                 # ※ an old measure
  - n: 9
    excluded: conditional             # ※ 冷凍する場合は… / 食べるときは…
