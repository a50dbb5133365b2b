id: 23-ebi-chili
recipe: 23-ebi-chili.json
# schema.org JSON-LD with HowToSection: the section names are not steps; the HowToSteps are numbered 1-6 across sections.
steps:
  - n: 1
    tasks:
      - [trim, "F:えび|むきえび"]                 # 背ワタを取り除く
      - [wipe]                                   # 水気を拭き取る
      - [sprinkle, "F:片栗粉"]
  - n: 2
    tasks:
      - [cut, "F:長ねぎ", "F:にんにく", "F:しょうが"]   # one verb, a list of objects: one task
      - [mix, "A:ケチャップ", "A:酒", "A:砂糖", "A:鶏ガラスープの素", "A:水"]
  - n: 3
    tasks:
      - [heat, "E:フライパン", "A:サラダ油"]        # 大さじ1 is a quantity
      - [bake, "F:えび|むきえび", "C:medium"]
      - [transfer]                               # 色が変わったら is a state clause
  - n: 4
    tasks:
      - [add, "E:フライパン", "A:サラダ油"]          # 足す
      - [stir_fry, "F:にんにく", "F:しょうが", "A:豆板醤", "C:low"]
  - n: 5
    tasks:
      - [pour, "A:ケチャップ", "A:酒", "A:砂糖", "A:鶏ガラスープの素", "A:水"]   # 香りが立ったら is a state clause
      - [boil]                                   # 煮立たせる
      - [add, "F:えび|むきえび"]                  # 戻し入れる
  - n: 6
    tasks:
      - [add, "F:長ねぎ"]
      - [pour, "F:水溶き片栗粉"]                  # とろみをつける is not an operation
      - [transfer, "U:器"]                        # 完成です is in the same sentence
