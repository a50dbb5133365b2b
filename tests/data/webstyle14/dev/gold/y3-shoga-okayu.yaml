# Gold for y3-shoga-okayu.html (webstyle14, writer y: a 薬膳 blogger; written and annotated blind from the spec;
# CC0-1.0). Three ld+json scripts: a BreadcrumbList, a carousel ItemList of ListItems holding only `url`s (other
# recipes of the site, this page among them), and the Recipe; only the Recipe is annotated (NOTES 10). HowToSteps
# `position`/`text`.
id: y3-shoga-okayu
recipe: y3-shoga-okayu.html
steps:
  - n: 1
    tasks:
      - [wash, "F:米"]                # 洗う
      - [drain, "U:ザル"]             # ザルにあげる
      - [rest, "S:30分"]              # 置く for a time
  - n: 2
    tasks:
      - [cut, "F:生姜"]               # 千切り (parallel, rule 4)
      - [cut, "F:長ねぎ|長ねぎ（白い部分）"]
  - n: 3
    tasks:
      - [add, "E:土鍋", "F:米", "A:水", "F:生姜"]   # 半量: not S
      - [heat, "C:high"]
  - n: 4
    tasks:
      - [boil]                        # 沸騰したら
      - [mix]                         # ひと混ぜする (webstyle13 NOTES 12); 底から: not coded
      - [add, "F:ささみ|鶏ささみ", "A:酒"]
      - [heat, "C:low"]               # 弱火にする
  - n: 5
    tasks:
      - [cover]                       # ? 蓋をずらしてのせる: 蓋をする (as y1 5)
      - [mix, "S:時々"]               # 混ぜながら
      - [simmer, "S:40分"]            # 炊く (listed simmer)
    dropped: [conditional]            # 〜そうなら…外してください: an action on a judgement
  - n: 6
    tasks:
      - [transfer, "F:ささみ|鶏ささみ"]   # 取り出す
      - [cut]                         # ? 裂く: 割く (listed cut) written with another kanji; 細かく of a tear: a size, not S
      - [transfer, "E:鍋"]            # 戻す
  - n: 7
    tasks:
      - [add, "F:長ねぎ|長ねぎ（白い部分）", "F:生姜"]   # 残りの: not a code
      - [simmer, "S:5分"]
      - [season, "A:塩"]
  - n: 8
    tasks:
      - [heat_off]
      - [pour, "A:ごま油"]            # 回しかける
      - [transfer, "U:器"]
      - [transfer, "F:クコの実"]      # のせる
    dropped: [comment]                # food-therapy note
