# Gold for s04-carrot-dressing-salad.html (webstyle7, writer s: supermarket / food-brand / cooperative recipe cards;
# written and annotated blind from the spec; CC0-1.0). HTML with one JSON-LD Recipe, two HowToSections (steps 1…5
# across them); the HTML body (ポイント, 保存, allergy) is not annotated.
id: s04-carrot-dressing-salad
recipe: s04-carrot-dressing-salad.html
steps:
  - n: 1
    tasks:
      - [peel, "F:にんじん"]
      - [grate]                     # すりおろす
      - [grate, "F:玉ねぎ"]         # ラップをせずに: negated, no task
      - [microwave, "E:電子レンジ|レンジ", "S:30秒"]   # 600W: no code
      - [boil]                      # ? 辛みを飛ばす read as 酸味を飛ばす (webstyle6 NOTES 9)
  - n: 2
    tasks:
      - [grate, "F:にんじん"]       # ? すりおろした: relative clause with another operation before it (rule 12); it qualifies にんじん only
      - [add, "U:保存瓶", "F:にんじん", "F:玉ねぎ", "A:やまぶき 純米酢|純米酢|酢", "A:サラダ油", "A:砂糖", "A:塩", "A:こしょう"]   # group A
      - [cover]                     # ふたをする
      - [sprinkle, "S:よく"]        # ? 振り混ぜる: the first verb 振る decides (rule 4), in its shaking sense (webstyle6 NOTES 9b)
  - n: 3
    tasks:
      - [cut, "F:レタス"]           # ちぎる; 食べやすい大きさ: a size
      - [marinate, "A:冷水|水", "S:5分"]   # ? 水につける read as 浸す (rule 15); シャキッとさせる has no row
      - [drain, "S:よく"]
  - n: 4
    tasks:
      - [trim, "F:ミニトマト"]      # ヘタを取る
      - [cut]
      - [cut, "F:きゅうり"]         # parallel construction with its own verb
  - n: 5
    tasks:
      - [transfer, "U:器", "F:野菜"]   # 盛り合わせる (first verb); a collective word as written
      - [pour, "F:ドレッシング"]    # 食べる直前に: a time; the recipe's own dressing is F
