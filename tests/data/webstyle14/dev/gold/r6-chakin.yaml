# Gold for r6-chakin.txt (webstyle14, writer r: a 割烹 head chef's kitchen notes; written and annotated blind from the
# spec; CC0-1.0). Recipe data, `1.`.
id: r6-chakin
recipe: r6-chakin.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:さつまいも"]         # 輪切り; 2cm厚さ: a size
      - [peel]                        # 厚めに: how much is removed, not S
    dropped: [comment]                # 注: advice with a reason
  - n: 2
    tasks:
      - [marinate, "A:水", "S:15分"]  # さらす; アクを抜く: 抜く has no row (not skim)
  - n: 3
    tasks:
      - [crack, "A:くちなしの実"]     # ? 割った (rule 12); the gardenia pod is a dried colouring, read as a spice (A)
      - [add, "E:鍋", "F:さつまいも", "A:水", "A:くちなしの実"]
      - [heat]                        # 火にかける
  - n: 4
    tasks:
      - [boil]                        # 沸いたら (rules 3, 14)
      - [heat, "C:low"]
      - [parboil, "S:15分"]           # 茹でる; 竹串がすっと通るまで: a state
  - n: 5
    tasks:
      - [drain]                       # ? 湯を捨てる: no row, the same sense as 湯を切る (rule 15)
      - [heat]                        # 火にかける; 再び: not S
      - [boil, "E:鍋"]                # ? 水分を飛ばす: 飛ばす (listed boil, of alcohol) of the water; 揺する has no row, its E attaches here (rule 5)
  - n: 6
    tasks:
      - [drain, "U:裏ごし器"]         # ? 裏ごしする: no row, a straining like 漉す (drain); the sieve read as U (like ザル)
  - n: 7
    tasks:
      - [transfer, "E:鍋"]            # 戻す
      - [add, "A:砂糖", "A:バター", "A:塩", "F:牛乳"]
      - [knead, "C:low"]              # 練り混ぜる: the first verb (rule 4)
  - n: 8
    tasks:
      - [heat_off, "T:木べら"]        # ? 木べらで持ち上げて…固さになったら: no row and a state; its T attaches to the next task (rule 5)
      - [transfer, "U:バット"]        # 広げる
      - [rest]                        # 冷ます
  - n: 9
    tasks:
      - [cut]                         # ? 8等分する (webstyle13 NOTES 12: 2等分 of a dough is cut)
      - [wrap, "U:ラップ"]            # 包む
      - [shape]                       # ? 茶巾に絞る: 絞る is listed drain, plainly another sense (a twisted shape): shape; ねじる has no row
  - n: 10
    tasks:
      - [cover]                       # ? ラップを外す: of a cover, as 蓋を取る (rule 15), not trim
      - [transfer, "U:器"]
