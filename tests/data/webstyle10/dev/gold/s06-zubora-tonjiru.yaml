# Gold for s06-zubora-tonjiru.txt (webstyle10, writer s: a ズボラ single-portion post; written and annotated blind
# from the spec; CC0-1.0).
id: s06-zubora-tonjiru
recipe: s06-zubora-tonjiru.txt
steps:
  - n: 1
    tasks:
      - [add, "E:鍋", "A:ごま油"]
      - [heat, "C:medium"]
      - [add, "F:豚こま|豚こま切れ肉"]   # そのまま: no code
      - [stir_fry]
  - n: 2
    tasks:
      - [add, "F:カット野菜|豚汁用カット野菜", "S:ドサッと"]   # ? ドサッと (all at once) as an adverb of manner, like 一気に
      - [stir_fry, "S:1分"]           # 肉の色が変わったら: a state
  - n: 3
    tasks:
      - [add, "A:水", "A:顆粒だし"]
      - [cover]
      - [boil]                        # 沸騰したら
      - [simmer, "C:low", "S:10分"]
    dropped: [conditional]            # アクは気になる人だけ取ればいい
  - n: 4
    tasks:
      - [heat_off]                    # 野菜がやわらかくなったら: a state
      - [mix, "A:みそ"]               # ? 溶き入れる: a 〜入れる compound, the first verb 溶く (mix) (rule 4)
    dropped: [comment]                # a reason (〜と…飛ぶので) and advice
  - n: 5
    tasks:
      - [cut, "F:長ねぎ", "T:キッチンバサミ"]
      - [sprinkle]                    # 散らす
  - n: 6
    tasks:
      - [transfer, "U:お椀|椀"]       # ? よそう as 盛る (webstyle9 NOTES 11); 完成！ in the same sentence
    dropped: [comment]                # storage
