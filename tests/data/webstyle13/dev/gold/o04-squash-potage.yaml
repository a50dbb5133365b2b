# Gold for o04-squash-potage.html (webstyle13, writer o: a Japanese blogger living abroad; written and annotated blind
# from the spec; CC0-1.0). HTML with one JSON-LD @graph (WebSite, Person, ImageObject, WebPage, Recipe) whose nodes
# point at each other by @id; the Recipe node's HowToSteps (`text` only) are the steps. The HTML body is not annotated.
id: o04-squash-potage
recipe: o04-squash-potage.html
steps:
  - n: 1
    tasks:
      - [microwave, "E:電子レンジ", "F:バターナッツスクワッシュ", "S:3分"]   # ? the topic is the object; 丸ごと: not S; a reason (皮がとても硬いので) inside the sentence
  - n: 2
    tasks:
      - [peel, "T:ピーラー"]          # 皮を剥く
      - [cut]                         # 縦半分に
      - [trim, "T:スプーン"]          # ? 種を取り除く: the part removed not coded (NOTES 14)
  - n: 3
    tasks:
      - [cut]                         # 2cm角: a size
      - [cut, "F:玉ねぎ"]             # 薄切りにする
  - n: 4
    tasks:
      - [add, "E:鍋", "A:バター|無塩バター"]
      - [dissolve, "C:medium"]        # ? medium-low（弱めの中火）: medium (section 3, 弱めの中火)
      - [add, "F:玉ねぎ"]
      - [stir_fry]                    # しんなりするまで: a state
  - n: 5
    tasks:
      - [add, "F:スクワッシュ|バターナッツスクワッシュ", "A:水", "A:ブイヨンキューブ|チキンブイヨンキューブ"]
      - [boil]                        # 沸騰したら (rule 3)
      - [heat, "C:low"]               # 弱火にする
      - [cover]
      - [simmer, "S:15分"]
  - n: 6
    tasks:
      - [heat_off]
      - [mix, "T:ハンドブレンダー"]   # ? 攪拌する: a synonym of 混ぜる (rule 15); an immersion blender typed T
  - n: 7
    tasks:
      - [add, "F:牛乳"]
      - [heat, "C:low"]               # ? 弱火にかけ…温める: one act (rule 2a, webstyle12 NOTES 17); 沸騰させないように: a negated purpose, no boil
      - [season, "A:Kosher salt"]
  - n: 8
    tasks:
      - [transfer, "U:器"]            # 盛る
      - [add, "F:サワークリーム", "T:スプーン"]   # ? 落とす (into); sour cream F like cream; 少し: a quantity
    dropped: [comment]
