# Gold for d06-oatmeal-okonomiyaki.html (webstyle10, writer d: a diet blog; written and annotated blind from the
# spec; CC0-1.0). HTML with JSON-LD, HowToSteps with `text` only; the HTML body is not annotated.
id: d06-oatmeal-okonomiyaki
recipe: d06-oatmeal-okonomiyaki.html
steps:
  - n: 1
    tasks:
      - [add, "U:耐熱ボウル|ボウル", "F:オートミール", "A:水"]
      - [mix]
      - [microwave, "E:レンジ|電子レンジ", "S:1分"]   # ? ラップなしで: no cover, ラップ not coded; 600W not S
  - n: 2
    tasks:
      - [cut, "F:キャベツ"]
      - [drain, "F:ツナ缶|ツナ|ツナ缶（水煮）"]   # 汁気を切る (rule 6)
  - n: 3
    tasks:
      - [add, "U:ボウル", "F:@1", "F:キャベツ", "F:ツナ|ツナ缶|ツナ缶（水煮）", "F:卵", "A:顆粒だし|顆粒和風だし"]   # 1のボウル: the container plus @1 (rule 10)
      - [mix, "S:よく"]
  - n: 4
    tasks:
      - [heat, "E:フライパン", "A:ごま油"]   # 油を熱する
      - [pour, "F:生地"]              # 流し入れる
      - [shape]                       # ? 丸く形を整える: 形を整える (shape); 丸く: a shape, not S
  - n: 5
    tasks:
      - [bake, "C:medium", "S:4分"]
      - [flip, "T:フライ返し"]        # 焼き色がついたら: a state
  - n: 6
    tasks:
      - [cover]
      - [bake, "C:low", "S:3分"]      # 蒸し焼きにする
  - n: 7
    tasks:
      - [transfer, "U:皿"]
      - [pour, "A:ソース|ソース（低糖質）", "A:マヨネーズ|マヨネーズ（カロリーハーフ）"]   # かける
      - [sprinkle, "F:かつお節", "F:青のり"]   # 散らす
  - n: 8
    excluded: comment                 # ポイント：… (〜ておくと…, a hypothetical) and a carbohydrate remark
  - n: 9
    excluded: comment                 # ? a nutrition line
