# Gold for y1-tebamoto-natsume.html (webstyle14, writer y: a 薬膳 (food-therapy) blogger; written and annotated blind
# from the spec; CC0-1.0). JSON-LD whose top node is a WebPage (with a BreadcrumbList) and whose `mainEntity` is the
# Recipe, nested, not in an @graph (NOTES 9). HowToSteps `text` only.
id: y1-tebamoto-natsume
recipe: y1-tebamoto-natsume.html
steps:
  - n: 1
    tasks:
      - [cut, "F:手羽元|鶏手羽元", "T:包丁"]   # ? 切り込みを入れる: a cut (as 包丁を入れる); 骨に沿って: not coded
      - [pour, "A:熱湯", "S:さっと"]  # かける; 臭みを取る: not a part, no trim
  - n: 2
    tasks:
      - [cut, "F:大根"]               # いちょう切り (parallel, verb elided: rule 4)
      - [cut, "F:長ねぎ"]
      - [cut, "F:生姜"]               # 皮ごと: not coded
  - n: 3
    tasks:
      - [wash, "F:なつめ|なつめ（乾燥）", "S:さっと"]   # ? dried jujubes read as a food (F), like クコの実
      - [marinate, "F:クコの実", "A:水", "S:5分"]   # 浸す; 戻す (rehydrate): no row
  - n: 4
    tasks:
      - [add, "E:鍋", "F:手羽元|鶏手羽元", "F:大根", "F:生姜", "A:水", "A:酒"]
      - [heat, "C:high"]
      - [boil]                        # 沸騰したら (rule 3)
      - [skim, "S:丁寧に"]
  - n: 5
    tasks:
      - [add, "F:なつめ|なつめ（乾燥）", "F:長ねぎ"]
      - [cover]                       # ? 蓋をずらしてのせる: 乗せる of a lid is 蓋をする (cover), not transfer; ずらす has no row
      - [simmer, "C:low", "S:40分", "S:コトコト"]
  - n: 6
    tasks:
      - [season, "A:塩", "A:こしょう"]
      - [add, "F:クコの実"]
      - [boil]                        # ひと煮立ちさせたら: a temporal clause of an operation (rule 3)
      - [heat_off]
  - n: 7
    tasks:
      - [transfer, "U:器"]
    dropped: [comment, comment]       # food-therapy notes
