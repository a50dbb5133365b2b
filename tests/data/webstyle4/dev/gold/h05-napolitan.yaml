# Gold for h05-napolitan.txt (webstyle4, writer h: home cook; written and annotated blind from the spec; CC0-1.0).
id: h05-napolitan
recipe: h05-napolitan.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:玉ねぎ"]       # parallel construction with elided verbs: one task per food (rule 4)
      - [cut, "F:ピーマン"]
      - [cut, "F:ウインナー"]
      - [drain, "F:マッシュルーム"]   # what drain removes (汁気) is not coded (rule 6); canned food is F
  - n: 2
    tasks:
      - [boil, "E:鍋", "A:お湯|湯"]   # 大きめ, たっぷり: size and quantity, not coded
      - [add, "A:塩"]
      - [parboil, "F:スパゲッティ"]
      # the boiled-up clause restates the parboil just instructed (rules 2a, 13)
      - [drain, "U:ザル"]
      - [mix, "A:オリーブオイル"]   # 半量 is a quantity (NOTES 12)
  - n: 3
    tasks:
      - [add, "E:フライパン", "A:オリーブオイル", "A:バター"]   # 残り, 半量: quantities
      - [heat, "C:medium"]
      - [stir_fry, "F:ウインナー", "F:玉ねぎ"]
  - n: 4
    tasks:
      - [add, "F:ピーマン", "F:マッシュルーム"]
      - [stir_fry, "S:さっと"]
      - [transfer, "E:フライパン"]   # push-to-one-side verb (寄せる) is transfer; the pan is where it happens
  - n: 5
    tasks:
      - [add, "A:ケチャップ", "A:ウスターソース", "A:砂糖"]
      - [stir_fry, "S:2分", "S:しっかり"]   # くらい is dropped from a duration
    dropped: [comment]
  - n: 6
    tasks:
      - [add, "F:牛乳", "F:@2|スパゲッティ"]   # the reference stands last and names only its own food (NOTES 15)
      - [stir_fry, "S:手早く"]
      - [add, "A:バター"]
      - [mix]
  - n: 7
    tasks:
      - [transfer, "U:皿"]
      - [sprinkle, "F:粉チーズ"]   # an optional clause in a sentence with another action is kept (rule 8)
    dropped: [comment]
