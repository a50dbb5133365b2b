# Gold for t07-mizuyokan.txt (webstyle12, writer t: a temple / 精進料理 column; written and annotated blind from the
# spec; CC0-1.0). Recipe data, unnumbered steps as blocks separated by blank lines (block 2 holds two lines).
id: t07-mizuyokan
recipe: t07-mizuyokan.txt
steps:
  - n: 1
    tasks:
      - [add, "E:鍋", "A:水"]
      - [sprinkle, "F:粉寒天"]        # ? 振り入れる (rule 4); 粉寒天 typed F, like a starch
      - [mix, "T:泡立て器", "S:よく"]
      - [rest, "S:五分|5分"]          # ? 置いて、なじませる: one act, the second restating the first (rule 2a); そのまま not S
  - n: 2
    tasks:
      - [heat, "E:鍋", "C:medium"]
      - [mix]                         # 混ぜながら (rule 2)
      - [boil]                        # 煮立てる; 煮立ちましたら restates it (rule 13)
      - [heat, "C:low"]
      - [simmer, "S:二分|2分"]
      - [dissolve, "F:寒天|粉寒天", "S:しっかり"]
    dropped: [comment]                # the second line: a reason
  - n: 3
    tasks:
      - [add, "A:砂糖"]
      - [dissolve]
      - [add, "F:こしあん", "S:少しずつ"]
      - [mix, "S:よく"]               # なめらかになるまで: a state
  - n: 4
    tasks:
      - [add, "A:塩"]                 # ひとつまみ: a quantity
      - [heat_off]                    # ? 再び煮立つ手前で: a point before the boil, not a boil; no task
    dropped: [comment]
  - n: 5
    tasks:
      - [mix, "E:鍋底|鍋", "T:ゴムべら", "S:ゆっくり"]   # ? 当てる has no row: its E word attaches to the next task (rule 5), its food (氷水) not coded
      - [rest]                        # 冷ます; とろみがつくまで: a state
  - n: 6
    tasks:
      - [pour, "U:型"]                # 流し入れる; 水で濡らした: no row
      - [crush, "T:竹串"]             # ? つぶす; 泡があれば: an optional clause in a sentence with another action, kept (rule 8)
  - n: 7
    tasks:
      - [rest]                        # 粗熱が取れたら (rule 3)
      - [add, "E:冷蔵庫"]             # ? 冷蔵庫に入れる: 入れる as written
      - [rest, "S:三時間|3時間"]      # 冷やし固める (rule 4)
  - n: 8
    tasks:
      - [cut, "U:型"]                 # ? 型から出す: 出す has no row, its U word attaches to the next task (rule 5); 切り分ける
      - [transfer, "U:器"]
