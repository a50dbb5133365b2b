# Gold for m03-clam-chowder.txt (webstyle4, writer m: recipe media; written and annotated blind from the spec; CC0-1.0).
# Dotted leaders between name and quantity are decoration (NOTES 3).
id: m03-clam-chowder
recipe: m03-clam-chowder.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:玉ねぎ", "F:じゃがいも", "F:にんじん"]   # 1cm角 is a size, not S
      - [cut, "F:ベーコン"]
    dropped: [not-procedure]   # fused heading after a full-width space (rule 9)
  - n: 2
    tasks:
      - [add, "E:鍋", "A:バター"]   # 半量 is a quantity (NOTES 12)
      - [dissolve, "C:medium"]
      - [stir_fry, "F:ベーコン", "F:玉ねぎ"]
      # turned-translucent clause: state
      - [add, "F:じゃがいも", "F:にんじん"]
      - [stir_fry, "S:2分"]
    dropped: [not-procedure]
  - n: 3
    tasks:
      - [add, "A:バター"]        # 残り is a quantity
      - [dissolve]
      - [sprinkle, "F:薄力粉"]   # sprinkle-in compound (rule 4)
      - [stir_fry, "C:low"]      # the until clause is a state clause
    dropped: [comment]           # コツ line
  - n: 4
    tasks:
      - [add, "A:水", "A:コンソメ"]
      - [mix, "T:木べら|ヘラ", "S:よく"]   # 底から only locates
      - [boil]
      - [cover]
      - [simmer, "C:low", "S:8分"]
    dropped: [not-procedure]     # heading fused with no separator (rule 9)
  - n: 5
    tasks:
      - [add, "F:あさり|あさり水煮缶"]   # ? 缶汁ごと (with its can liquid) read as a manner of adding, not a second object (NOTES 15)
      - [pour, "F:牛乳", "S:少しずつ"]
      - [heat, "C:medium"]
      - [heat_off]               # the just-before-boiling noun is no boil verb
    dropped: [comment]           # POINT line
  - n: 6
    tasks:
      - [season, "A:塩", "A:こしょう"]
      - [transfer, "U:器"]
      - [sprinkle, "F:パセリ"]
    dropped: [not-procedure]
