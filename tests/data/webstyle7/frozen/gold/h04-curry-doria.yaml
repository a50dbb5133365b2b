# Gold for h04-curry-doria.txt (webstyle7, writer h: a busy parent's blog; written and annotated blind from the
# spec; CC0-1.0). Steps are blocks numbered 「1.」, each line ends a sentence; microwave and toaster.
id: h04-curry-doria
recipe: h04-curry-doria.txt
steps:
  - n: 1
    tasks:
      - [spread, "U:耐熱皿", "A:バター", "S:薄く"]   # ? 薄く as degree
      - [transfer, "F:ごはん"]      # 広げる
      - [add]                       # 入れる
    dropped: [conditional]          # 〜かったら…てもOK: an optional alternative (webstyle6 NOTES 6)
  - n: 2
    tasks:
      - [transfer, "E:冷蔵庫", "F:カレー|カレー（残りもの）"]   # 出す (take out), the source coded (webstyle6 NOTES 9, 11)
      - [add, "U:耐熱容器"]
      - [microwave, "E:レンジ|電子レンジ", "S:1分半"]   # 温める in the microwave, written (600W gives no code)
    dropped: [comment]              # a reason and a plea
  - n: 3
    tasks:
      - [pour, "F:ごはん", "F:カレー"]   # かける; ごはんの上に: a food as destination (rule 5)
      - [crack, "F:卵"]             # 割り入れる; くぼませる has no row
  - n: 4
    tasks:
      - [transfer, "F:ピザ用チーズ|チーズ"]   # のせる; たっぷり: quantity
      - [bake, "E:トースター", "S:8分"]
    dropped: [conditional]          # 〜人は (webstyle6 NOTES 6)
  - n: 5
    tasks:
      - [dissolve, "F:チーズ|ピザ用チーズ"]   # ? とろける read as 溶ける, an intransitive temporal clause (rule 14)
      - [transfer]                  # 取り出す
      - [sprinkle, "A:ドライパセリ|パセリ"]   # dried herbs are A (section 1); あれば inside a sentence with another action (rule 8)
    dropped: [comment, comment]     # a warning in two sentences (！ ends the first)
