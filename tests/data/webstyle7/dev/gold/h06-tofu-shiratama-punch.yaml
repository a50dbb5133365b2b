# Gold for h06-tofu-shiratama-punch.txt (webstyle7, writer h: a busy parent's blog; written and annotated blind
# from the spec; CC0-1.0). Steps are blocks numbered 「1.」, each line ends a sentence; sweets (白玉) with a drink.
id: h06-tofu-shiratama-punch
recipe: h06-tofu-shiratama-punch.txt
steps:
  - n: 1
    tasks:
      - [add, "U:ボウル|ボール", "F:白玉粉"]
      - [add, "F:豆腐|絹ごし豆腐", "S:少しずつ"]   # 加えながら (rule 2)
      - [knead]                     # こねる; the hands are no tool
    dropped: [comment, conditional] # 〜になればOK: a guide; かたかったら…足してね
  - n: 2
    tasks:
      - [shape]                     # 丸める; 直径2cm: a size
      # ? 押してへこませる: no row; 軽く stays uncoded, no task follows in the step
  - n: 3
    tasks:
      - [boil, "E:鍋", "A:お湯|湯"] # たっぷり: quantity
      - [add, "F:白玉"]             # the shaped dumplings, named as in the text
      - [parboil, "S:1〜2分"]       # 浮き上がってきてから: 浮く is a state verb
  - n: 4
    tasks:
      - [transfer, "A:冷水|水"]     # 冷水にとる (webstyle6 NOTES 10)
      - [rest]                      # 冷ます
      - [drain, "U:ざる|ザル"]      # ざるにあげる
      - [drain]                     # 水を切る: two drains (webstyle6 NOTES 10)
  - n: 5
    tasks:
      - [peel, "F:キウイ"]
      - [cut]
      - [drain, "F:フルーツ缶|フルーツ缶（みかん・パイン・桃など）"]   # ? 実とシロップに分ける read as 汁を切る (rule 15), not cut
  - n: 6
    tasks:
      - [transfer, "U:ガラスの器|器", "F:白玉", "F:フルーツ|フルーツ缶", "F:キウイ"]   # 盛る
      - [pour, "A:シロップ", "F:サイダー"]   # ? syrups are A (section 1); サイダー typed F like a juice; 注いだら完成
    dropped: [comment]              # 〜と…残りますよ
