# Gold for b02-shokupan.json (webstyle12, writer b: a bread and 和菓子 class handout; written and annotated blind from
# the spec; CC0-1.0). JSON-LD, recipeInstructions as HowToSections (their `name` a title, not annotated) of HowToSteps
# with `position` and `text`, numbered from 1 across the sections.
id: b02-shokupan
recipe: b02-shokupan.json
steps:
  - n: 1
    tasks:
      - [add, "U:ボウル", "F:強力粉", "A:砂糖", "A:塩"]
      - [mix]
      - [add, "F:ドライイースト"]     # くぼませる has no row
  - n: 2
    tasks:
      - [heat, "F:牛乳", "S:35℃"]    # 35℃に温めた牛乳: a relative clause (rule 12)
      - [mix, "F:牛乳", "A:ぬるま湯"] # 合わせる
      - [pour]                        # 注ぐ; イーストめがけて: no code
  - n: 3
    tasks:
      - [mix, "T:カード"]             # ? 切るように: a simile, no cut; ? a dough scraper typed T
      - [knead, "U:こね台", "S:15分"] # ? 出す has no row: its U word attaches to the knead (rule 5); ひとかたまりになったら: a state
  - n: 4
    tasks:
      - [transfer, "A:バター"]        # のせる
      - [wrap]                        # 包み込む (rule 4)
      - [knead, "S:5分"]              # なめらかになるまで: a state
    dropped: [comment]                # ※ 室温に戻しておくこと (NOTES: 戻す in another sense, no task)
  - n: 5
    tasks:
      - [shape, "F:生地"]             # 丸める
      - [spread, "A:油|油（型・ボウル用）", "U:ボウル"]   # 油を塗ったボウル: a relative clause (rule 12); 薄く not S
      - [add, "U:ボウル"]
      - [cover, "U:ラップ"]           # ラップをかける (webstyle11 NOTES 19)
      - [rest, "S:30℃", "S:50分"]     # ? 発酵させる read as letting stand (b01 5)
  - n: 6
    tasks:
      - [transfer, "F:生地"]          # 取り出す
      - [cut, "T:スケッパー"]         # ? 2等分する (b01 7); 押す, ガスを抜く have no row
      - [shape]                       # 丸める
  - n: 7
    tasks:
      - [drain, "U:濡れ布巾", "S:固く"]   # ? 固く絞った濡れ布巾: a relative clause of 絞る (rule 12); 固く as S (degree)
      - [cover, "U:濡れ布巾"]         # ? 布巾をかける (b01 7)
      - [rest, "S:20分"]              # 休ませる
  - n: 8
    tasks:
      - [shape, "T:めん棒"]           # のばす; 縦20cmの楕円形に: a size and shape
      - [wrap, "S:くるくると|くるくる"]   # ? 巻く; 三つ折りにする has no row; くるくると as S (webstyle11)
  - n: 9
    tasks:
      - [spread, "A:バター|バター（型用）", "U:食パン型"]   # バターを塗った食パン型: a relative clause (rule 12)
      - [add, "U:食パン型"]           # ? 並べて入れる: one act, the main verb 入れる (webstyle11 NOTES 17 ひろげて入れる; k04 3); 2つ: a quantity
  - n: 10
    tasks:
      - [rest, "S:35℃", "S:40分"]     # ? 二次発酵させる; 8分目まで膨らむまで: a state
      - [heat, "E:オーブン", "C:preheat", "S:190℃"]   # 途中で: no code
  - n: 11
    tasks:
      - [bake, "E:オーブン", "S:190℃", "S:30分"]
    dropped: [conditional]            # 〜場合は…かぶせる
  - n: 12
    tasks:
      - [transfer, "U:型"]            # 型から取り出す; 焼き上がったら restates the bake (rule 13); すぐに not S
      - [rest, "U:網"]                # 冷ます; 網の上で
    dropped: [comment]                # ※ a tip worded as a result
