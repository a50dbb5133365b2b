# Gold for b04-shiraae.html (webstyle8, writer b: a baby-food / elder-care / dietitian site; written and annotated
# blind from the spec; CC0-1.0). HTML with JSON-LD; HowToSteps with `name` (a title, not a sentence, webstyle7
# NOTES 1) and `text`; group headers "【下味】" and "【和え衣】" as ingredient strings; the body is not annotated.
id: b04-shiraae
recipe: b04-shiraae.html
steps:
  - n: 1
    tasks:
      - [wrap, "F:豆腐|木綿豆腐", "T:キッチンペーパー"]   # paper that wraps to blot is T (section 1)
      - [transfer, "U:耐熱皿"]        # のせる
      - [microwave, "E:電子レンジ", "S:2分"]   # （600W）: an aside
      - [cover]                       # 重しをする
      - [rest, "S:20分"]              # おく with a duration
      - [drain, "S:しっかり"]         # ? 水切りする as 水を切る (rule 15)
  - n: 2
    tasks:
      - [add, "A:塩", "A:熱湯|湯"]    # 塩を入れた熱湯: a relative clause (rule 12); （分量外）: an aside
      - [parboil, "F:ほうれん草", "A:熱湯|湯", "S:1分"]
      - [transfer, "A:冷水|水"]       # 冷水にとる (webstyle7 r06)
      - [drain]                       # 水気をしぼる
      - [cut]                         # 3cm長さ: a size
  - n: 3
    tasks:
      - [cut, "F:にんじん", "F:こんにゃく"]
      - [parboil, "F:こんにゃく"]     # 下ゆでする; ? アクを抜く (leaching, not skimming) has no row
  - n: 4
    tasks:
      - [add, "E:小鍋|鍋", "A:だし", "A:醤油", "F:にんじん", "F:こんにゃく"]   # 【下味】の材料: the group
      - [heat, "C:medium"]            # 中火にかける
      - [simmer]                      # 汁気がなくなるまで: a state
      - [rest]                        # 冷ます; そのまま: no code
  - n: 5
    tasks:
      - [add, "U:すり鉢", "F:豆腐|木綿豆腐"]
      - [crush]                       # すりつぶす (as b01); なめらかになるまで: a state
      - [add, "F:白すりごま|すりごま|ごま", "A:砂糖", "A:うすくち醤油|醤油", "A:塩"]   # 【和え衣】の材料
      - [mix, "S:よく"]               # ? すり混ぜる: the first verb する has no row, 混ぜる decides; さらに: sequence word
  - n: 6
    tasks:
      - [drain, "F:@2", "F:@4"]       # ? 水気をきった: a relative clause over two references (rules 10, 12)
      - [add, "F:@2", "F:@4", "F:@5"] # 5に: a reference as destination
      - [mix, "S:さっくりと|さっくり"]   # 和える; さっくり as ざっくり (webstyle7 NOTES 16)
      - [transfer, "U:器"]
  - n: 7
    excluded: comment                 # 栄養士より: advice (〜ましょう) and a remark
