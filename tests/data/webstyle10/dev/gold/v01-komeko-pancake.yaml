# Gold for v01-komeko-pancake.json (webstyle10, writer v: an allergy-friendly recipe site; written and annotated
# blind from the spec; CC0-1.0). JSON-LD, HowToSteps with a short `name` (a title, not a sentence) and `text`.
id: v01-komeko-pancake
recipe: v01-komeko-pancake.json
steps:
  - n: 1
    tasks:
      - [add, "U:ボウル", "F:米粉|米粉（製菓用）", "F:ベーキングパウダー|ベーキングパウダー（アルミフリー）", "A:きび砂糖|砂糖", "A:塩"]
      - [mix, "T:泡立て器", "S:ぐるぐると|ぐるぐる"]   # ? ぐるぐると as S
    dropped: [comment]                # a reason and reassurance (ふるわなくても大丈夫)
  - n: 2
    tasks:
      - [add, "F:豆乳|豆乳（無調整）", "A:植物油"]
      - [mix]                         # なめらかになるまで: a state
    dropped: [conditional]            # ? a substitution for some children (代える has no row)
  - n: 3
    tasks:
      - [rest, "S:5分"]               # 置く with a duration
    dropped: [comment]
  - n: 4
    tasks:
      - [heat, "E:フライパン", "C:medium"]
      - [transfer, "U:ぬれぶきん"]    # ? 置く with only a place (rule 11): the pan onto a wet cloth; the cloth typed U; 落ち着かせる has no row
  - n: 5
    tasks:
      - [heat, "C:low"]               # ? 弱火に戻す as 弱火にする (rule 15), not 戻す (transfer)
      - [pour, "F:生地", "T:お玉"]    # 流し入れる; 高い位置から: no code
  - n: 6
    tasks:
      - [flip]                        # 穴があき, 乾いてきたら: states
  - n: 7
    tasks:
      - [cover]
      - [bake, "S:2分"]               # the skewer check after it has no listed verb (焼き上がり a noun)
  - n: 8
    tasks:
      - [transfer, "U:お皿|皿"]
      - [pour, "A:メープルシロップ"]  # syrups are A
  - n: 9
    excluded: comment                 # a label-checking note
