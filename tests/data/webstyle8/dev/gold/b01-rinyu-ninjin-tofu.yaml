# Gold for b01-rinyu-ninjin-tofu.txt (webstyle8, writer b: a baby-food / elder-care / dietitian site; written and
# annotated blind from the spec; CC0-1.0). One step a line; 裏ごし, すりつぶす, 月齢 notes, a 栄養士コメント step.
id: b01-rinyu-ninjin-tofu
recipe: b01-rinyu-ninjin-tofu.txt
steps:
  - n: 1
    tasks:
      - [peel, "F:にんじん"]          # 皮をむく
      - [cut]                         # 5mm幅の輪切り: the cut's size
  - n: 2
    tasks:
      - [add, "E:小鍋|鍋", "F:にんじん", "A:水"]   # かぶるくらいの: a quantity; （分量外）: an aside
      - [cover]
      - [parboil, "C:low", "S:15分"]  # ゆでる; 指でつぶせるくらい…なるまで: a state
  - n: 3
    tasks:
      # ? ゆで上がった restates the parboil just instructed, across the step boundary (rule 13; webstyle7 NOTES 9)
      - [drain, "F:にんじん", "U:裏ごし器"]   # ? 裏ごしする as 漉す (webstyle7 NOTES 12); a sieve typed U as ザル
    dropped: [comment]                # ※ line: a guide (〜が目安です)
  - n: 4
    tasks:
      - [parboil, "F:豆腐|絹ごし豆腐", "A:熱湯|湯", "S:1分"]
      - [crush, "U:すり鉢"]           # ? すりつぶす: the first verb する has no row, the second (潰す) decides
  - n: 5
    tasks:
      - [mix, "F:@3", "F:@4"]         # 合わせる
      - [shape, "A:昆布だし|だし"]    # ? のばす (thinning with stock) as the listed row as written (webstyle7 NOTES 11b); なめらかにする: no row
  - n: 6
    tasks:
      - [transfer, "E:小鍋|鍋"]       # 戻す
      - [heat, "C:low"]               # 温める
      - [add, "F:水溶き片栗粉|片栗粉"] # a starch, F; とろみをつける has no row
  - n: 7
    tasks:
      - [rest]                        # 冷ます; 人肌くらいまで: no code; あげる (feed) has no row
  - n: 8
    excluded: comment                 # 栄養士コメント: a remark and feeding advice
