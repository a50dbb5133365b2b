# Gold for t01-gomadofu.txt (webstyle12, writer t: a temple / 精進料理 column in a 典座's voice; written and annotated
# blind from the spec; CC0-1.0). Recipe data; group 【かけ醤油】 ended by a blank line.
id: t01-gomadofu
recipe: t01-gomadofu.txt
steps:
  - n: 1
    tasks:
      - [add, "F:白胡麻|白胡麻（洗い胡麻）", "E:鍋"]
      - [heat, "C:low"]               # 弱火にかける
      - [mix, "T:木べら"]             # 混ぜながら (rule 2); 煎る has no row; 焦がさぬよう: a negated purpose
      - [transfer, "U:擂り鉢"]        # 香りが立ちましたら: a state (rule 2b); すぐに not S
  - n: 2
    tasks:
      - [crush, "T:擂り粉木", "S:三十分|30分", "S:ゆっくりと|ゆっくり"]   # ? 擂る read as crush (rule 15: grinding seeds to a paste); ゆっくりと as S (manner)
    dropped: [comment]                # the mindfulness aside
  - n: 3
    tasks:
      - [add, "F:本葛", "U:ボウル"]
      - [add, "A:昆布だし", "S:少しずつ"]   # 半量: a quantity
      - [dissolve, "S:よく"]          # 指先で: a body part, no code
  - n: 4
    tasks:
      - [add, "U:擂り鉢", "F:胡麻|白胡麻", "A:だし|昆布だし"]   # ? 擂り鉢の胡麻に: container and food as destination (rule 5); のばす of a paste thinned with stock: not shape (NOTES 15), no task
      - [mix, "F:@3|葛|本葛"]         # 合わせる; 3の葛 (rule 10)
      - [drain, "U:さらし|さらしの布", "E:鍋"]   # ? 漉し入れる: a 〜入れる compound takes the first verb (rule 4), 漉す; a straining cloth typed U by use, like a sieve
  - n: 5
    tasks:
      - [heat, "E:鍋", "C:medium"]
      - [knead, "T:木べら", "S:絶えず"]   # ? 練り混ぜる (rule 4: 練る); 絶えず as S (frequency, like 時々)
      - [heat, "C:low"]               # 固まり始めましたら: a state
      - [add, "A:塩", "A:酒"]
      - [knead, "S:十五分|15分"]      # 練り上げる (rule 4); 艶が出るまで: a state
  - n: 6
    tasks:
      - [pour, "U:流し缶"]            # 流し入れる; 水で濡らした: 濡らす has no row, its food not coded (rule 2b); ならす has no row
      - [rest]                        # 粗熱が取れましたら (rule 3)
      - [rest, "E:冷蔵庫", "S:二時間|2時間"]   # 冷やし固める (rule 4: 冷やす)
  - n: 7
    tasks:
      - [boil, "A:醤油", "A:昆布だし", "E:小鍋|鍋"]   # ? ひと煮立ちさせる read as 煮立たせる (webstyle11 NOTES 14); かけ醤油の材料: the group's members
      - [rest]                        # 冷ましておく
  - n: 8
    tasks:
      - [cut]                         # 切り分ける
      - [transfer, "U:器"]
      - [pour, "A:醤油", "A:昆布だし"]   # ? かけ醤油 is the group's name: its members, also after step 7 boiled them (webstyle11 NOTES 4, 割下)
      - [serve, "A:わさび"]
    dropped: [comment]
