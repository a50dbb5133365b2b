id: 11-potato-salad
recipe: 11-potato-salad.txt
# Block steps with headings; every heading is dropped as not-procedure (rule 9), even when it is an operation (つぶす, 和える).
steps:
  - n: 1
    tasks:
      - [peel, "F:じゃがいも"]
      - [cut]
      - [add, "E:鍋"]
      - [pour, "A:水"]                  # かぶるくらいの is a quantity
      - [heat, "C:medium"]
      - [parboil, "S:15分"]             # やわらかくなるまで is a state clause
    dropped: [not-procedure]
  - n: 2
    tasks:
      - [cut, "F:きゅうり"]
      - [sprinkle, "A:塩"]
      - [rest, "S:5分"]
      - [drain]                         # 水気を絞る
      - [cut, "F:にんじん"]
      - [add, "E:鍋", "F:@1"]           # a container named with a reference: the container plus @1 (rule 10)
      - [parboil, "S:3分"]
      - [cut, "F:ハム"]
    dropped: [not-procedure]
  - n: 3
    tasks:
      - [drain, "U:ザル"]               # 湯を切る
      - [transfer, "U:ボウル"]
      - [crush, "T:マッシャー"]         # 熱いうちに gives no code
    dropped: [not-procedure]
  - n: 4
    tasks:
      - [rest]                          # 粗熱が取れたら
      # a reference introducing a list applies to each food of it (rule 10)
      - [add, "F:@2|野菜", "F:@2|ハム"]
      - [add, "A:マヨネーズ", "A:酢", "A:塩こしょう"]
      - [mix, "S:よく"]
    dropped: [not-procedure, conditional]   # heading 和える; 足りなければ… is a judgement-dependent action
