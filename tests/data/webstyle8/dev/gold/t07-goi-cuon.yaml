# Gold for t07-goi-cuon.json (webstyle8, writer t: a translated foreign-cuisine site; written and annotated blind from
# the spec; CC0-1.0). JSON-LD, HowToSteps whose `name` is a label 「STEP n」 (a title, not a sentence, webstyle7
# NOTES 1) beside the `text`; 【タレ】 as an ingredient string; rice-paper rolls (くぐらせる, 巻く).
id: t07-goi-cuon
recipe: t07-goi-cuon.json
steps:
  - n: 1
    tasks:
      - [parboil, "F:ビーフン", "A:熱湯|湯", "S:3分"]   # たっぷりの: a quantity
      - [drain, "U:ザル"]             # ザルにあげる
      - [wash, "A:冷水|水"]
      - [drain, "S:よく"]             # 水気を切る
  - n: 2
    tasks:
      - [trim, "F:エビ|むきエビ"]     # 背ワタを取る
      - [add, "A:塩", "A:湯"]         # 塩を入れた湯: a relative clause (rule 12); （分量外）: an aside
      - [parboil, "A:湯"]             # 色が変わるまで: a state
      - [cut]                         # 厚さを半分に
  - n: 3
    tasks:
      - [cut, "F:にんじん"]
      - [cut, "F:レタス"]             # ちぎる; 食べやすく: not S
      # ? 葉をつむ (picking the leaves) has no row: no task, the herbs uncoded
  - n: 4
    tasks:
      - [add, "U:バット", "A:水"]     # ? 水を張る as 入れる (rule 15)
      - [marinate, "F:ライスペーパー", "S:5秒"]   # くぐらせる; 1枚ずつ: a quantity
      - [transfer, "U:まな板"]        # ? 広げる; 濡らした (濡らす has no row); まな板 typed U (a board)
    dropped: [comment]                # a reassurance
  - n: 5
    tasks:
      - [transfer, "F:ライスペーパー", "F:レタス", "F:ビーフン", "F:にんじん", "F:ミント", "F:パクチー"]   # のせる; ライスペーパーの手前1/3に: a food as destination (rule 5)
      # ? 折りたたむ has no row: no task
      - [wrap]                        # ひと巻きする
  - n: 6
    tasks:
      - [transfer, "F:エビ|むきエビ"] # 並べる; 3切れ: a quantity
      - [wrap, "S:しっかり"]          # 巻く
  - n: 7
    tasks:
      - [mix, "A:スイートチリソース", "A:ナンプラー", "F:ライム汁"]   # タレの材料: the group 【タレ】
      - [add, "U:小皿|皿"]
      - [cut, "F:生春巻き"]
      - [serve]                       # 添える
    dropped: [conditional]            # ? すぐに食べない時は…: an option (webstyle7 NOTES 5)
