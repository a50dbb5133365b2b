# Gold for o02-banana-bread.json (webstyle13, writer o: a Japanese blogger living abroad; written and annotated blind
# from the spec; CC0-1.0). JSON-LD, recipeInstructions three HowToSections whose itemListElement are HowToSteps with
# `text` only; steps numbered 1-9 across the sections; section names are titles (not annotated).
id: o02-banana-bread
recipe: o02-banana-bread.json
steps:
  - n: 1
    tasks:
      - [heat, "E:オーブン", "C:preheat", "S:350°F|175℃"]   # ? 予熱する (webstyle12 NOTES 20); °F as S, the ℃ gloss in brackets an alternative
      - [spread, "U:ローフパン", "A:バター", "S:薄く"]   # ? ローフパン typed U (a tin, like 型); 薄く of a coat as S (NOTES 18)
      - [transfer, "U:クッキングシート"]   # 敷く (things); a lining sheet is U
  - n: 2
    tasks:
      - [add, "U:耐熱ボウル|ボウル", "A:バター"]
      - [microwave, "E:電子レンジ", "S:30秒"]   # 電子レンジで…加熱する
      - [dissolve]                    # 溶かす (melt)
    dropped: [comment]
  - n: 3
    tasks:
      - [add, "U:ボウル|別のボウル", "F:バナナ|完熟バナナ"]
      - [crush, "T:フォーク", "S:細かく"]
    dropped: [comment]                # 置いたバナナが一番甘い: a remark
  - n: 4
    tasks:
      - [dissolve, "A:バター|無塩バター"]   # ? 溶かしたバター: a relative clause with an operation in between (rule 13)
      - [add, "A:バター|無塩バター", "A:ブラウンシュガー"]
      - [mix, "T:泡立て器"]
      - [add, "F:卵", "A:バニラエクストラクト"]   # ? vanilla extract A (a flavouring, like spices)
      - [mix, "S:よく"]
  - n: 5
    tasks:
      - [mix, "F:薄力粉|薄力粉（all-purpose flour）", "F:ベーキングソーダ", "A:Kosher salt"]   # ? 合わせる: mix (section 3)
      - [add]                         # ? ふるい入れる: ふるう has no row, read by 入れる (webstyle12 NOTES 12)
      - [mix, "T:ゴムべら", "S:さっくり"]
    dropped: [comment]
  - n: 6
    tasks:
      - [cut, "F:くるみ"]             # 刻んだくるみ (rule 12)
      - [add, "F:くるみ"]
      - [mix, "S:軽く"]
  - n: 7
    tasks:
      - [pour, "F:生地", "U:ローフパン"]   # 流し入れる; ならす has no row
  - n: 8
    tasks:
      - [bake, "E:オーブン", "S:350°F", "S:55〜60分"]
    dropped: [no-cooking]             # ? a doneness check with a skewer (webstyle12 NOTES 8)
  - n: 9
    tasks:
      - [rest, "U:型", "S:10分"]      # ? 型のまま: the tin named in the clause of 冷ます
      - [transfer, "U:ケーキクーラー"]   # ? 取り出す; a cooling rack typed U (a place things go)
      - [rest, "S:完全に"]            # ? 完全に as S (degree, like しっかり)
