# Gold for b04-yakisoba.txt (written for this project, CC0-1.0). Blank-line separated step blocks, (n) numbers.
id: b04-yakisoba
recipe: b04-yakisoba.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:豚肉|豚バラ薄切り肉"]
      - [cut, "F:キャベツ"]  # parallel construction: ざく切り(にする) elided
      - [cut, "F:玉ねぎ"]  # noun+する スライスする; 薄く is the shape of the cut, not S
      - [cut, "F:にんじん"]  # noun form 拍子木切りにする
    dropped: [not-procedure]
  - n: 2
    tasks:
      - [cut, "F:蒸し中華麺", "U:袋"]  # 切り込みを入れる is cut; the bag is named as the destination of the cut
      - [microwave, "U:袋", "E:電子レンジ", "S:1分"]  # ? 袋ごと (bag and all) coded as the container; 600W is power, not S
    dropped: [not-procedure]
  - n: 3
    tasks:
      - [heat, "E:フライパン", "A:サラダ油", "C:medium"]
      - [stir_fry, "F:豚肉|豚バラ薄切り肉"]  # object separated from its verb by the state clause 色が変わるまで
      - [add, "F:にんじん", "F:玉ねぎ", "F:キャベツ", "F:もやし"]
      - [stir_fry]
      - [sprinkle, "A:塩", "A:こしょう"]  # 塩、こしょう written on one list line: two ingredients
      - [transfer, "U:バット"]
    dropped: [not-procedure]
  - n: 4
    tasks:
      - [add, "E:フライパン", "F:麺|蒸し中華麺"]
      - [mix]  # ほぐす
      - [pour, "A:水"]
      - [transfer, "F:麺|蒸し中華麺"]  # 広げたら: 広げる is a listed transfer verb; a temporal clause of an operation is a task
      - [bake, "S:2分"]  # ? compound 焼きつける: first verb 焼く (rule 4); あまり触らずに is not an operation
    dropped: [not-procedure, comment]  # POINT line: 〜ことで…仕上がります
  - n: 5
    tasks:
      - [add, "F:@3"]
      - [add, "A:ソース|みどりウスターソース"]
      - [stir_fry, "S:手早く"]
      - [transfer, "U:器"]
      - [sprinkle, "F:青のり"]
      - [serve, "F:紅しょうが"]
    dropped: [not-procedure, reference]  # pointer to another recipe
