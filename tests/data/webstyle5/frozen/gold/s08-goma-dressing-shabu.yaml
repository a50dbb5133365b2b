# Gold for s08-goma-dressing-shabu.txt (webstyle5, writer s: seasoning maker; written and annotated blind from the
# spec; CC0-1.0). Each line is a step; full-width ［材料］/［作り方］ headers.
id: s08-goma-dressing-shabu
recipe: s08-goma-dressing-shabu.txt
steps:
  - n: 1
    tasks:
      - [add, "U:ボウル|ボール", "F:マルミ白ねりごま|白ねりごま|ねりごま", "A:マヨネーズ", "A:しょうゆ", "A:酢", "A:砂糖", "F:白すりごま"]   # group by its name (ごまドレッシングの材料); a paste and sesame are F
      - [mix, "T:泡立て器"]        # 混ぜ合わせる; until-smooth clause: state
  - n: 2
    tasks:
      - [cut, "F:レタス"]          # ちぎる
      - [cut, "F:きゅうり"]        # parallel construction (rule 4)
      - [cut, "F:ミニトマト"]      # 4等分に切る
  - n: 3
    tasks:
      - [boil, "E:鍋", "A:湯"]
      - [add, "A:酒"]
      - [heat, "C:low"]            # ? the not-boiling degree clause (沸騰しない程度) is a negated operation: no boil task
      - [transfer, "F:豚肉|豚ロースしゃぶしゃぶ用肉"]   # 広げる; 1枚ずつ is no S
      - [add]                      # 入れる
      # colour-change clause: state
      - [drain, "U:ザル"]          # ザルにあげる; すぐに: sequence
  - n: 4
    tasks:
      # 冷水にとらずに: a negated operation, no task (NOTES 10)
      - [rest, "F:豚肉|豚ロースしゃぶしゃぶ用肉", "U:ザル"]   # ? 粗熱を取る; the topic goes to the first task of the chain, ザルの上で is where it happens
    dropped: [comment]             # a reason remark
  - n: 5
    tasks:
      - [transfer, "U:器", "F:@2|野菜", "F:@4|豚肉"]
      - [pour, "F:@1|ドレッシング"]   # the dressing made in step 1 is an intermediate product
    dropped: [conditional]         # ※ note with 〜場合は (NOTES 6)
