# Gold for v03-tonyu-stew.html (webstyle10, writer v: an allergy-friendly recipe site; written and annotated blind
# from the spec; CC0-1.0). HTML with JSON-LD, HowToSteps with `text` only; the allergen and parents' sections of the
# body are not annotated.
id: v03-tonyu-stew
recipe: v03-tonyu-stew.html
steps:
  - n: 1
    tasks:
      - [cut, "F:鶏肉|鶏もも肉"]      # 一口大: a size
      - [sprinkle, "A:塩"]            # ふる; the bracket (分量外) gives no codes
  - n: 2
    tasks:
      - [peel, "F:じゃがいも"]        # 皮をむく
      - [cut]
      - [marinate, "A:水"]            # さらす
      - [cut, "F:玉ねぎ"]             # parallel, the verb elided (rule 4)
      - [cut, "F:にんじん"]
  - n: 3
    tasks:
      - [cut, "F:ブロッコリー"]       # 小房に分ける
      - [parboil, "A:塩"]             # ? 塩ゆでする: 茹でる with salt, the salt coded (webstyle9 NOTES 11)
      - [drain, "U:ザル"]             # ザルにあげる
  - n: 4
    tasks:
      - [heat, "E:鍋", "A:植物油"]
      - [bake, "F:鶏肉|鶏もも肉"]     # 皮目から: no code
      - [add, "F:玉ねぎ", "F:にんじん", "F:じゃがいも"]   # 色が変わったら: a state
      - [stir_fry]
  - n: 5
    tasks:
      - [sprinkle, "F:米粉"]          # ふり入れる (rule 4)
      - [stir_fry, "C:low", "S:1分"]  # 粉っぽさがなくなるまで: a state
    dropped: [comment]                # a reason and reassurance
  - n: 6
    tasks:
      - [add, "A:水"]
      - [mix]
      - [cover]
      - [simmer, "C:medium", "S:15分"]   # 煮込む; 弱めの中火
  - n: 7
    tasks:
      - [add, "F:豆乳|無調整豆乳"]
      - [heat, "C:low"]               # 温める
    dropped: [comment]                # a reason and a negated instruction (煮立たせないで)
  - n: 8
    tasks:
      - [season, "A:塩", "A:こしょう"]   # 味を調える
      - [add, "F:ブロッコリー"]
      - [mix]                         # ? ひと混ぜする as 混ぜる (rule 15)
  - n: 9
    tasks:
      - [transfer, "U:器"]            # 盛りつける
    dropped: [comment]                # why no roux is used
  - n: 10
    excluded: comment                 # a credit line (rule 16)
