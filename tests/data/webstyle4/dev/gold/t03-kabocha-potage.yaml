# Gold for t03-kabocha-potage.txt (webstyle4, writer t: terse; written and annotated blind from the spec; CC0-1.0).
id: t03-kabocha-potage
recipe: t03-kabocha-potage.txt
steps:
  - n: 1
    tasks:
      - [trim, "F:かぼちゃ"]   # seeds and pith are not coded
      - [peel]
      - [cut]
      - [cut, "F:玉ねぎ"]
  - n: 2
    tasks:
      - [add, "U:耐熱容器", "F:かぼちゃ"]
      - [cover, "U:ラップ"]
      - [microwave, "E:電子レンジ", "S:5分"]   # the bracketed power gives no codes
  - n: 3
    tasks:
      - [dissolve, "E:鍋", "A:バター", "C:low"]
      - [stir_fry, "F:玉ねぎ"]   # the until-soft clause is a state clause
  - n: 4
    tasks:
      - [add, "F:@2", "A:水", "A:コンソメ"]
      - [heat, "C:medium"]
      - [boil]
      - [cover]
      - [simmer, "C:low", "S:10分"]
  - n: 5
    tasks:
      - [heat_off]
      - [crush, "T:マッシャー", "F:かぼちゃ"]   # a potato masher is a hand tool (NOTES 16); the until-smooth clause is a state clause
  - n: 6
    tasks:
      - [add, "F:牛乳"]
      - [heat, "C:low"]
      - [season, "A:塩"]
  - n: 7
    tasks:
      - [pour, "U:器"]
      - [pour, "F:生クリーム"]   # an optional clause in a sentence with another action is kept (rule 8)
