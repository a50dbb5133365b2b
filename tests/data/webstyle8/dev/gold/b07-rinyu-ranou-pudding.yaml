# Gold for b07-rinyu-ranou-pudding.txt (webstyle8, writer b: a baby-food / elder-care / dietitian site; written and
# annotated blind from the spec; CC0-1.0). One step a line; a custard set in a pot (foil caps, a cloth lining the
# pot, residual heat), allergy and 月齢 notes.
id: b07-rinyu-ranou-pudding
recipe: b07-rinyu-ranou-pudding.txt
steps:
  - n: 1
    tasks:
      - [crush, "F:バナナ", "T:フォーク"]   # つぶす; なめらかになるまで: a state
  - n: 2
    tasks:
      - [add, "E:小鍋|鍋", "F:豆乳|無調整豆乳"]   # soy milk like milk, F
      - [heat, "C:low"]               # 温める; 人肌程度に: no code
    dropped: [comment]                # 沸騰させないで: negated
  - n: 3
    tasks:
      - [mix, "U:ボウル|ボール", "F:卵黄"]   # ほぐす
      - [add, "F:@1", "F:@2", "S:少しずつ"]
      - [mix, "T:泡立て器"]
  - n: 4
    tasks:
      - [drain, "U:茶こし"]           # こしながら; 茶こし U (as b03)
      - [pour, "U:器"]                # 流し入れる; （ココット）: an aside; 耐熱の小さい, 2個: no code
      - [skim, "T:スプーン"]          # ? すくい取る the foam as アクを取る (webstyle7 NOTES 13 keeps すくう's skim sense for foam)
  - n: 5
    tasks:
      - [cover, "U:器", "U:アルミホイル"]   # ? かぶせる (foil over the cups) as 蓋をする (as n05)
      - [transfer, "U:ふきん|布巾", "E:鍋"]   # 敷いた: a relative clause (rule 12); ? a cloth lining the pot is U by use
      - [transfer, "E:鍋"]            # 並べる
      - [pour, "A:湯"]                # 器の高さの半分まで: a quantity
      - [cover]                       # ふたをずらしてのせる (as t05, b02)
      - [heat, "C:low", "S:12分"]     # 加熱する without レンジ is heat (webstyle7 NOTES 17)
  - n: 6
    tasks:
      - [heat_off]
      - [rest, "S:10分"]              # おく; ふたをしたまま: a state kept
      - [heat]                        # ? 余熱で火を通す is [heat] (webstyle7 NOTES 17)
  - n: 7
    tasks:
      - [transfer]                    # 取り出す
      - [rest]                        # 粗熱をとる
      - [rest, "E:冷蔵庫", "S:30分"]  # 冷やす
    dropped: [no-cooking]             # the skewer check
  - n: 8
    excluded: comment                 # 【月齢メモ】: feeding notes, advice (〜ましょう)
