# Gold for b02-zengayu.txt (webstyle8, writer b: a baby-food / elder-care / dietitian site; written and annotated
# blind from the spec; CC0-1.0). Steps are blocks numbered 「1.」, each line ends a sentence; rice porridge in a pot.
id: b02-zengayu
recipe: b02-zengayu.txt
steps:
  - n: 1
    tasks:
      - [wash, "F:米", "S:軽く"]
      - [drain, "U:ザル"]             # ザルにあげる
  - n: 2
    tasks:
      - [add, "E:鍋", "F:米", "A:水"] # 厚手の, 分量の: no code
      - [marinate, "S:30分"]          # ? 浸水させる as 浸す (rule 15)
  - n: 3
    tasks:
      # ふたをせずに: negated, no task
      - [heat, "C:medium"]            # 中火にかける
      - [boil]                        # 沸騰したら
      - [mix, "T:木べら"]             # ひと混ぜする; 鍋底から: a place, no code
    dropped: [comment]                # a warning with a reason
  - n: 4
    tasks:
      - [cover]                       # ? ふたをずらしてのせる as 蓋をする (as t05)
      - [simmer, "C:low", "S:40分"]   # ? 炊く; ごく弱火 read as low
    dropped: [comment]                # 途中でかき混ぜると…混ぜないで: hypothetical and negated
  - n: 5
    tasks:
      - [heat_off]
      - [cover]
      - [rest, "S:10分"]              # 蒸らす
  - n: 6
    tasks:
      - [add, "A:塩"]
      - [mix, "S:大きく"]             # ? 大きく as a manner adverb; 底から: a place
    dropped: [conditional]            # 〜場合は (webstyle7 NOTES 5)
  - n: 7
    excluded: comment                 # a storage note (webstyle7 NOTES 4)
