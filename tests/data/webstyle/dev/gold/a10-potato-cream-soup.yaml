# Gold for a10-potato-cream-soup.txt (written for this project, CC0-1.0; annotated blind from the spec).
id: a10-potato-cream-soup
recipe: a10-potato-cream-soup.txt
steps:
  - n: 1
    tasks:
      - [peel, "F:じゃがいも"]
      - [cut]
      - [marinate, "A:水", "S:さっと"]
      - [cut, "F:玉ねぎ"]
      - [cut, "F:ベーコン"]
    dropped: [not-procedure]  # the preparation heading
  - n: 2
    tasks:
      - [add, "E:鍋", "A:バター"]
      - [dissolve, "C:low"]
      - [stir_fry, "F:ベーコン", "F:玉ねぎ", "S:じっくり"]
    dropped: [not-procedure]
  - n: 3
    tasks:
      - [drain, "F:じゃがいも"]  # the turned-clear clause is a state: its onion is not coded
      - [add, "F:じゃがいも"]
      - [stir_fry, "S:さっと"]
      - [add, "A:水", "A:顆粒コンソメ"]
      - [cover]
      - [simmer, "C:medium", "S:10分"]
      - [heat_off]  # the potatoes-soft clause is a state
    dropped: [not-procedure]
  - n: 4
    tasks:
      - [crush, "T:木べら", "F:じゃがいも", "S:粗く"]  # degree of a crush (as puripuri-1)
    dropped: [not-procedure, comment]  # ? the blender sentence has no listed operation (use is not one): comment, not conditional
  - n: 5
    tasks:
      - [add, "F:牛乳"]
      - [heat, "C:low"]
      - [season, "A:塩", "A:こしょう"]
      - [heat_off]  # the simmering-gently clause is a state (verb not in the table)
    dropped: [not-procedure, comment]  # heading fused with no separator; the note-mark warning
  - n: 6
    tasks:
      - [transfer, "U:器"]
      - [sprinkle, "A:粗びき黒こしょう"]
    dropped: [conditional]  # if-you-have-it parsley, the sentence's only action
