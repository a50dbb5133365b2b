# Gold for b07-mitarashi.txt (webstyle12, writer b: a bread and 和菓子 class handout; written and annotated blind from
# the spec; CC0-1.0). Recipe data, steps opened by ❶…❾ (not a step-number form of recipe-format.md: the steps are
# numbered from 1 by position, which gives the same numbers); group 【みたらしあん】 ended by a blank line.
id: b07-mitarashi
recipe: b07-mitarashi.txt
steps:
  - n: 1
    tasks:
      - [add, "U:ボウル", "F:上新粉"]
      - [add, "A:ぬるま湯", "S:少しずつ"]   # 加えながら (rule 2)
      - [mix]                         # 手で: a body part
      - [shape]                       # まとめる; 耳たぶくらいの固さに: a state
  - n: 2
    tasks:
      - [cut, "F:生地"]               # ちぎる; 4つに: a size
      - [transfer, "E:蒸し器", "U:ぬれ布巾"]   # ? 敷く (things); a wet cloth laid under typed U (webstyle11 濡れ布巾)
      - [transfer]                    # 並べる
      - [steam, "C:high", "S:20分"]
  - n: 3
    tasks:
      - [transfer, "F:生地", "U:ぬれ布巾", "U:ボウル"]   # ? 取り出す; 蒸し上がった restates the steam just instructed (rule 13); ぬれ布巾ごと: the cloth coded
      - [knead, "T:すりこ木"]         # ? 練る; つくようにして: 搗く has no row, a manner; 熱いうちに: no code
    dropped: [comment, comment]       # ※ a warning; 作業する has no row
  - n: 4
    tasks:
      - [cut]                         # ? 24等分する (b01 7); なめらかになったら: a state
      - [shape]                       # 丸める; 刺す has no row, 竹串 no later task
  - n: 5
    tasks:
      - [heat, "U:焼き網|網", "C:medium"]   # ? 焼き網 typed U (webstyle11)
      - [transfer, "F:団子"]          # 並べる
      - [mix]                         # ? 転がしながら: 転がす as listed (mix), turning skewers on a grill
      - [bake]                        # 焼き目がつくまで: a state
  - n: 6
    tasks:
      - [add, "E:小鍋|鍋", "A:醤油", "A:砂糖", "A:みりん", "A:水", "F:片栗粉"]   # みたらしあんの材料: the group's members; すべて not S
      - [mix, "S:よく"]
      - [heat, "C:medium"]
  - n: 7
    tasks:
      - [mix, "T:木べら", "S:絶えず"] # ? 絶えず as S (t01 5)
      - [heat_off]                    # とろみがついて透明感が出たら: a state
  - n: 8
    tasks:
      - [bake, "F:団子"]              # ? 焼いた団子: a relative clause (rule 12); other operations in between (rule 13)
      - [pour, "F:あん", "F:団子"]    # ? かける; あん (not the group's name みたらしあん): the recipe's own sauce typed F; 団子に: a food as destination (rule 5); たっぷりと not S
      - [transfer, "U:器"]            # 盛る
  - n: 9
    excluded: comment                 # ※ remarks; ※ a leftover tip (webstyle11 h04 8)
