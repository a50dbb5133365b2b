# Gold for b05-ringo-jelly.txt (webstyle8, writer b: a baby-food / elder-care / dietitian site; written and annotated
# blind from the spec; CC0-1.0). One step a line; gelatine jelly (ふやかす, a hand blender, 冷やし固める), grams.
id: b05-ringo-jelly
recipe: b05-ringo-jelly.txt
steps:
  - n: 1
    tasks:
      - [sprinkle, "F:粉ゼラチン|ゼラチン", "A:水|水（ふやかし用）"]   # ふり入れる (rule 4); 水に: the destination; 分量の: no code
      - [marinate, "S:10分"]          # ? ふやかす (soak until swollen) as 浸す (rule 15); 〜ておく
  - n: 2
    tasks:
      - [trim, "F:りんご"]            # 皮と芯を除く
      - [cut]                         # 2mmの薄切り: a size
  - n: 3
    tasks:
      - [add, "E:鍋", "F:りんご", "A:水", "A:砂糖"]
      - [heat, "C:medium"]            # 中火にかける
      - [boil]                        # 煮立ったら
      - [heat, "C:low"]               # 弱火にする
      - [cover]
      - [simmer, "S:10分"]
  - n: 4
    tasks:
      # りんごが…やわらかくなったら: a state
      - [heat_off]
      - [mix, "T:ハンドブレンダー"]   # ? 撹拌する as かき混ぜる (rule 15); a hand blender typed T (a hand tool); なめらかになるまで: a state
  - n: 5
    tasks:
      - [add, "F:@1"]
      - [mix, "T:ゴムべら", "S:よく"]
      - [dissolve, "S:完全に"]        # 溶かす
    dropped: [comment]                # a reason that restates the instruction (webstyle7 NOTES 4); 沸騰させると: hypothetical
  - n: 6
    tasks:
      - [add, "F:レモン汁"]           # juices are F
      - [mix]
      # 鍋底を氷水にあてながら: あてる has no row (webstyle7 NOTES 13); とろみがつくまで: a state
      - [rest]                        # 冷ます
  - n: 7
    tasks:
      - [pour, "U:器"]                # 流し入れる
      - [rest, "E:冷蔵庫", "S:3時間以上|3時間"]   # 冷やし固める: first verb 冷やす (rule 4)
  - n: 8
    dropped: [no-cooking, comment]    # a check by pressing (webstyle7 NOTES 6); a storage note
