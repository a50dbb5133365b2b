id: 17-carbonara
recipe: 17-carbonara.txt
steps:
  - n: 1
    tasks:
      - [add, "U:ボウル", "F:卵", "F:粉チーズ", "A:黒こしょう"]
      - [mix, "S:よく"]
  - n: 2
    tasks:
      - [cut, "F:ベーコン"]
      - [crush, "F:にんにく"]                   # 潰す
  - n: 3
    tasks:
      - [boil, "E:鍋", "A:お湯|湯"]             # 沸かす; たっぷり is a quantity
      - [add, "A:塩"]
      - [parboil, "F:スパゲッティ"]             # 袋の表示通りに gives no code
  - n: 4
    tasks:
      - [add, "E:フライパン", "A:オリーブオイル", "F:にんにく"]   # その間に gives no code
      - [heat, "C:low"]
      - [add, "F:ベーコン"]                     # 香りが出たら is a state clause
      - [stir_fry]                              # カリッとするまで is a state clause
  - n: 5
    tasks:
      - [drain, "F:スパゲッティ", "U:ザル"]
      - [add, "E:フライパン", "F:@4"]            # 4のフライパン: container plus @4 (rule 10)
      - [heat_off]
  - n: 6
    tasks:
      - [add, "F:@1|卵液"]
      - [mix, "T:トング", "S:手早く"]            # 絡める
    dropped: [comment]                          # 余熱で火を通すのがポイント！ is advice, not an instruction
  - n: 7
    tasks:
      - [transfer, "U:皿"]
      - [sprinkle, "A:黒こしょう"]               # optional clause in a sentence with another action: kept
