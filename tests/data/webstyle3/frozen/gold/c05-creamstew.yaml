# Gold for c05-creamstew.txt (batch A, written and annotated blind from the spec; CC0-1.0).
id: c05-creamstew
recipe: c05-creamstew.txt
steps:
  - n: 1
    tasks:
      - [trim, "F:鶏肉|鶏もも肉"]  # removing fat: trim sense; the fat is not coded
      - [cut]
      - [knead, "A:塩", "A:こしょう", "S:軽く"]
  - n: 2
    tasks:
      - [peel, "F:じゃがいも", "F:にんじん"]
      - [cut, "F:じゃがいも"]  # parallel construction with an elided verb (rule 4)
      - [cut, "F:にんじん"]
      - [cut, "F:玉ねぎ"]
  - n: 3
    tasks:
      - [cut, "F:ブロッコリー"]
      - [transfer, "U:耐熱皿|皿"]
      - [sprinkle, "A:水"]  # the bracketed aside gives no codes
      - [cover, "U:ラップ", "S:ふんわり"]  # ? wrap-cover idiom with the hang verb read as the listed wrap-cover verb (rule 15); the film is U (covering)
      - [microwave, "E:電子レンジ", "S:1分半"]  # power in brackets: no code
    dropped: [comment, comment]  # ※ note: its unquoted question mark ends a sentence, so the note is two sentences (rule 1)
  - n: 4
    tasks:
      - [add, "E:鍋", "A:バター"]
      - [dissolve, "C:medium"]
      - [bake, "F:鶏肉|鶏もも肉"]  # skin side first: part not coded
      - [flip]  # the browned clause restates the bake (rule 2a)
      - [add, "F:玉ねぎ", "F:にんじん", "F:じゃがいも"]
      - [stir_fry, "S:2分"]
  - n: 5
    tasks:
      - [add, "A:水", "A:コンソメ", "A:ローリエ"]
      - [cover]
      - [boil]  # temporal clause of a listed operation (rule 3)
      - [heat, "C:low"]
      - [simmer, "S:10〜15分"]
      - [skim, "S:丁寧に"]  # temporal (it will appear), not a conditional
  - n: 6
    tasks:
      - [dissolve, "E:フライパン", "A:バター", "C:low"]
      - [sprinkle, "F:薄力粉"]  # sprinkle-in compound (rule 4)
      - [stir_fry, "T:木べら|ヘラ", "S:2分"]  # do-not-burn purpose clause: verb not in the table
    dropped: [not-procedure, not-procedure]  # step title fused by a full-width space; the doneness-check line, as the done-when line of puripuri-6 step 4
  - n: 7
    tasks:
      - [add, "F:牛乳", "S:少しずつ"]
      - [mix, "T:泡立て器", "S:よく"]
    dropped: [comment]
  - n: 8
    tasks:
      - [add, "F:@7", "E:鍋", "F:@5"]  # a container named with a reference: its own code plus the reference (rule 10)
      - [mix]
      - [simmer, "C:low", "S:5分"]
      - [season, "A:塩", "A:こしょう"]
      - [add, "F:ブロッコリー"]
      - [boil]  # ? bring-to-a-brief-boil (noun + causative) taken as the listed boil verb (rule 15)
    dropped: [comment, comment, reference]  # ※ advice; quoted chat (one sentence: text in quotes belongs to its sentence); pointer with a recipe ID
