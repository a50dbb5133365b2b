# Gold for c6-annin.txt (webstyle14, writer c: a retired 町中華 cook; written and annotated blind from the spec;
# CC0-1.0). Recipe data, `1.`; group 【シロップ】 shares 水 and 砂糖 with the main list and ends at a blank line.
id: c6-annin
recipe: c6-annin.txt
steps:
  - n: 1
    tasks:
      - [sprinkle, "F:粉ゼラチン", "A:水"]   # ? ふり入れる: sprinkle (rule 4); 水に: the water as destination; ふやかす: no row
  - n: 2
    tasks:
      - [add, "E:鍋", "F:牛乳", "A:砂糖"]   # 半量: not S
      - [heat, "C:low"]               # 温める
      - [dissolve, "A:砂糖"]          # 砂糖が溶けたら (rule 14)
      - [heat_off]
    dropped: [comment]                # a reason and a negated instruction (沸かさないこと)
  - n: 3
    tasks:
      - [add, "F:@1|ゼラチン|粉ゼラチン"]   # 1のゼラチン (rule 10)
      - [mix, "S:よく"]
      - [dissolve]                    # 溶かし
      - [add, "F:牛乳", "A:アーモンドエッセンス"]   # ? 残りの: not a code; the essence is a flavouring (A, as webstyle13's バニラエクストラクト)
  - n: 4
    tasks:
      - [transfer, "U:ボウル"]        # 移す
      - [mix, "T:ゴムべら"]           # 底を氷水に当てながら: 当てる has no row, no task; A words are not carried (rule 5)
      - [rest]                        # 冷やす; とろみがつくまで: a state
  - n: 5
    tasks:
      - [pour, "U:器"]                # 流す
      - [rest, "E:冷蔵庫", "S:3時間"] # 冷やし固める: the first verb (rule 4)
  - n: 6
    tasks:
      - [add, "E:小鍋|鍋", "A:水", "A:砂糖"]   # シロップの水と砂糖: the members named
      - [boil]                        # 煮立て
      - [heat_off]
      - [add, "F:レモン汁"]           # a juice is F (section 1)
      - [rest]                        # 冷ます
  - n: 7
    tasks:
      - [pour, "F:杏仁豆腐", "F:@6|シロップ"]   # ? 固まった杏仁豆腐: 固まる has no row (no task); 6のシロップ: a reference with a food (rule 10)
      - [serve, "F:みかん|みかん缶", "F:クコの実"]   # ? 飾る; クコの実: a dried fruit, F (not a spice)
    dropped: [comment]
