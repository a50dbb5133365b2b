# Gold for s02-chirashizushi.html (webstyle7, writer s: supermarket / food-brand / cooperative recipe cards; written
# and annotated blind from the spec; CC0-1.0). HTML with JSON-LD in an @graph (Organization, WebPage, Recipe);
# three HowToSections, steps numbered 1…7 across them; the HTML body is not annotated (webstyle6 NOTES 1).
id: s02-chirashizushi
recipe: s02-chirashizushi.html
steps:
  - n: 1
    tasks:
      - [wash, "F:米"]
      - [drain, "U:ざる|ザル"]      # ざるにあげる
      - [rest, "S:30分"]
      - [add, "E:炊飯器", "F:米", "A:水"]
      - [simmer]                    # ? 炊く; かために read as a result, not S
  - n: 2
    tasks:
      # ? 炊き上がったごはん restates the 炊く just instructed, across the step boundary (rule 13; NOTES), its head coded on the main task
      - [transfer, "F:ごはん", "U:ボウル|ボール"]   # 大きめの: no code
      - [pour, "A:ハナマル すし酢|すし酢|ハナマルすし酢"]   # 回しかける; product name with the generic name (webstyle6 NOTES 3)
      - [mix, "T:しゃもじ"]         # 切るように: a simile
      - [rest, "T:うちわ"]          # ? 冷ます; あおぐ has no row, its fan attaches to the next task (rule 5); 人肌程度まで: no code
  - n: 3
    tasks:
      - [crack, "U:ボウル|ボール", "F:卵"]   # 割りほぐす
      - [add, "A:砂糖", "A:塩"]
      - [mix]
      - [add, "E:フライパン", "A:サラダ油", "S:薄く"]   # ? 油をひく; 薄く as degree
      - [heat, "C:low"]
      - [pour, "F:卵液"]            # 流し入れる; 薄焼き卵を作る: 作る has no row (no bake task)
      - [rest]                      # ? 冷めたら after another operation (rule 14)
      - [cut]                       # 細切り; 錦糸卵にする: にする, no row
  - n: 4
    tasks:
      - [cut, "F:れんこん"]
      - [marinate, "A:酢水|酢"]     # ? さらす; 酢水 (分量外): the bracket gives no code, the word 酢水 is coded
      - [parboil, "A:熱湯|湯", "S:1分"]
      - [drain, "U:ざる|ザル"]
      - [mix, "A:酢|酢（れんこん用）"]   # からめる; 熱いうちに: a state
  - n: 5
    tasks:
      - [trim, "F:絹さや"]          # 筋を取る
      - [parboil]                   # ? 塩ゆでする as 茹でる; the 塩 inside the word and the bracket give no code
      - [cut]
  - n: 6
    tasks:
      - [add, "F:酢飯", "F:れんこん", "F:いりごま（白）|いりごま|ごま"]   # 酢飯に: a food as destination; sesame is F
      - [mix, "S:さっくりと|さっくり"]   # ? さっくり as ざっくり
      - [transfer, "U:器"]
  - n: 7
    tasks:
      - [sprinkle, "F:錦糸卵|卵", "F:えび|むきえび（ボイル）|むきえび", "F:絹さや"]   # 散らす; 彩りよく: no code
      - [transfer, "F:刻みのり|のり"]   # のせる
