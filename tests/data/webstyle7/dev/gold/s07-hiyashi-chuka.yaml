# Gold for s07-hiyashi-chuka.html (webstyle7, writer s: supermarket / food-brand / cooperative recipe cards; written
# and annotated blind from the spec; CC0-1.0). HTML with one JSON-LD Recipe, a plain HowToStep list; noodles.
id: s07-hiyashi-chuka
recipe: s07-hiyashi-chuka.html
steps:
  - n: 1
    tasks:
      - [cut, "F:きゅうり"]         # 斜め薄切り
      - [cut]                       # 細切り
      - [cut, "F:ハム|ロースハム"]
      - [cut, "F:トマト"]
  - n: 2
    tasks:
      - [mix, "F:卵"]               # 溶きほぐす
      - [add, "A:塩"]               # ひとつまみ: quantity
      - [heat, "A:サラダ油", "E:フライパン"]   # 油を熱したフライパン: a separate heat task (rule 5)
      - [bake, "E:フライパン", "F:薄焼き卵|卵"]   # ? 薄焼き卵を焼く: the thin omelette named as the object
      - [cut]
  - n: 3
    tasks:
      - [boil, "E:鍋", "A:湯"]      # たっぷり: quantity
      - [mix, "F:めん|ゴールデン麺 冷やし中華（スープ付）|冷やし中華"]   # ? ほぐしながら: ほぐす as listed (mix); the object on the ながら clause's task (as k02)
      - [add]
      - [parboil, "S:2分"]          # 表示どおり: no code
  - n: 4
    tasks:
      - [drain, "U:ざる|ザル"]      # ざるにあげる
      - [knead, "A:流水|水"]        # ? もみ洗い: the first verb もむ decides (rule 4), though the sense is washing
      # ? 氷水でしめる: しめる has no row, no task; the ice water is not carried
      - [drain, "S:しっかり"]
  - n: 5
    tasks:
      - [transfer, "U:器", "F:めん"]
      - [transfer, "F:具"]          # のせる; 彩りよく: no code; 具: a collective word as written
      - [pour, "A:スープ"]          # ? the packet soup typed A (a bought sauce, like めんつゆ), not the recipe's own liquid
    dropped: [conditional]          # お好みで… the only action (rule 8)
