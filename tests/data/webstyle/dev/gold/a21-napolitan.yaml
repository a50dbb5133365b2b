# Gold for a21-napolitan.txt (written for this project, CC0-1.0; annotated blind from the spec).
id: a21-napolitan
recipe: a21-napolitan.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:玉ねぎ"]
      - [cut, "F:ピーマン"]
      - [cut, "F:ウインナー"]
      - [drain, "F:マッシュルーム|マッシュルーム缶"]  # the can liquid is what drain removes: not coded
  - n: 2
    tasks:
      - [boil, "E:鍋", "A:お湯"]
      - [add, "A:塩"]
      - [parboil, "F:スパゲッティ", "S:1分"]  # ? one-minute-longer-than-the-packet: a duration, S
      # boiled-up clause restates the parboil (rule 2a)
      - [drain, "U:ザル"]
      - [mix, "A:オリーブオイル"]  # the coat verb is mix
    dropped: [comment, comment]
  - n: 3
    tasks:
      - [dissolve, "E:フライパン", "A:バター"]
      - [stir_fry, "F:ウインナー", "F:玉ねぎ", "F:ピーマン", "C:medium"]
      - [add, "F:マッシュルーム|マッシュルーム缶"]  # the gone-soft clause is a state
      - [add, "A:ケチャップ", "A:ウスターソース", "A:砂糖"]  # letter mark A expanded in list order
      - [stir_fry, "S:1〜2分", "S:しっかり"]
    dropped: [comment]
  - n: 4
    tasks:
      - [add, "F:@2|スパゲッティ"]
      - [stir_fry, "T:トング", "S:手早く"]
  - n: 5
    tasks:
      - [transfer, "U:器"]
      - [pour, "F:粉チーズ", "A:タバスコ"]  # optional clause kept beside another action (rule 8); hot sauce is A, grated cheese F
    dropped: [reference]
