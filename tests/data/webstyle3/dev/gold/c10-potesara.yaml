# Gold for c10-potesara.txt (batch A, written and annotated blind from the spec; CC0-1.0).
id: c10-potesara
recipe: c10-potesara.txt
steps:
  - n: 1
    tasks:
      - [peel, "F:じゃがいも"]
      - [cut]  # 1.5cm dice: size, not S
      - [marinate, "A:水", "S:さっと"]
      - [cut, "F:にんじん"]
  - n: 2
    tasks:
      - [add, "U:耐熱容器", "F:じゃがいも", "F:にんじん"]
      - [cover, "U:ラップ", "S:ふんわりと|ふんわり"]
      - [microwave, "E:電子レンジ", "S:6分"]  # ? put-in-the-microwave idiom with the hang verb: microwave, not pour (rule 15); about-marker dropped
    dropped: [not-procedure, conditional]  # done-when line (as puripuri-6 step 4); if still hard...
  - n: 3
    tasks:
      - [crush, "T:フォーク", "S:粗く"]  # coarseness of a crush is degree, as 細かく潰す in puripuri-1
      - [mix, "A:酢", "A:塩", "A:こしょう"]
      - [season]
      - [rest]
  - n: 4
    tasks:
      - [cut, "F:きゅうり", "T:スライサー"]  # ? slice + do, taken as the listed thin-slice verb (rule 15); thinness of a cut is not S; the slicer is a hand tool
      - [sprinkle, "A:塩"]
      - [rest, "S:5分"]
      - [drain, "S:ぎゅっと"]  # softened clause is a state
  - n: 5
    tasks:
      - [cut, "F:ハム"]
      - [cut, "F:ゆで卵"]
  - n: 6
    tasks:
      - [rest, "F:@3"]  # intransitive temporal clause of a listed operation, with its subject (rule 14)
      - [add, "F:@4", "F:@5", "A:マヨネーズ", "A:砂糖"]  # group ★ in list order
      - [mix, "S:さっくりと|さっくり"]
      - [season, "A:塩", "A:こしょう"]
      - [transfer, "U:器"]
    dropped: [comment, comment, reference]  # ※ advice; serving suggestion; pointer with a recipe ID (the leading ☆ is a decoration, not a group)
