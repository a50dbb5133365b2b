# Gold for n02-hanjuku-nitamago.txt (webstyle8, writer n: an SNS post turned recipe; written and annotated blind from
# the spec; CC0-1.0). One step a line; soft-boiled eggs marinated in a bag.
id: n02-hanjuku-nitamago
recipe: n02-hanjuku-nitamago.txt
steps:
  - n: 1
    excluded: comment                 # 出したてのを使う (使う has no row); 戻さなくてOK (negated)
  - n: 2
    tasks:
      - [boil, "E:鍋", "A:お湯|湯"]   # 沸かす; たっぷりの: a quantity
      - [add, "T:おたま|お玉", "F:卵", "S:そーっと|そっと"]   # ? そーっと as そっと
  - n: 3
    tasks:
      - [boil]                        # 再沸騰したら (rule 3)
      - [parboil, "C:medium", "S:6分半"]   # （とろとろ派は…）: a bracketed alternative gives no codes (rule 1)
  - n: 4
    tasks:
      - [transfer, "A:氷水|水"]       # 氷水にとる; すぐ: not S
      - [rest, "S:5分"]               # 冷やす
  - n: 5
    tasks:
      - [peel]                        # 殻をむく; the bracket: an aside
  - n: 6
    tasks:
      - [add, "U:ポリ袋|袋", "A:めんつゆ|めんつゆ（2倍濃縮）", "A:水", "A:みりん", "F:にんにく|にんにく（チューブ）"]   # tube garlic as おろしにんにく, F
      - [knead]                       # 揉み混ぜる: first verb 揉む (rule 4)
      - [add, "F:卵"]                 # 空気を抜く, しばる: no row (webstyle7 NOTES 13)
  - n: 7
    tasks:
      - [marinate, "E:冷蔵庫", "S:一晩"]   # 漬ける; the remark after the emoji is the same sentence, kept
