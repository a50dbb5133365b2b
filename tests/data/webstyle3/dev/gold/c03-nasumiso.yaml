# Gold for c03-nasumiso.txt (batch A, written and annotated blind from the spec; CC0-1.0).
id: c03-nasumiso
recipe: c03-nasumiso.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:なす"]  # cut-off compound: first verb (rule 4); the stem is not coded
      - [cut]  # halve lengthwise
      - [cut]  # ? score idiom (切り込みを入れる) taken as cut, like 包丁を入れる; slant and depth are the shape of a cut, not S (rule 7)
      - [cut]
      - [marinate, "A:水", "S:5分"]
      # remove-bitterness verb (アクを抜く) is not skim and not in the table: no task
      - [drain, "U:ザル"]
      - [wipe, "T:キッチンペーパー", "S:しっかり"]  # what wipe removes is not coded (rule 6)
  - n: 2
    tasks:
      - [trim, "F:ピーマン"]
      - [cut]
      - [cut, "F:しょうが"]
  - n: 3
    tasks:
      - [mix, "A:味噌", "A:砂糖", "A:みりん", "A:酒", "A:水"]  # group ☆
  - n: 4
    tasks:
      - [add, "E:フライパン", "A:油|サラダ油"]
      - [heat, "C:medium"]
      - [stir_fry, "F:しょうが", "F:ひき肉|豚ひき肉"]
      # crumbly-state clause: no task, its food not coded (rule 2b)
      - [sprinkle, "A:塩", "A:こしょう"]
      - [transfer]
  - n: 5
    tasks:
      - [add, "E:フライパン", "A:油|サラダ油"]
      - [transfer, "F:なす"]  # skin-side-down phrase: no code
      - [bake]  # until-browned clause is part of this bake
      - [flip]
      - [bake, "S:1分"]
      - [add, "F:ピーマン"]
      - [stir_fry]
  - n: 6
    tasks:
      - [add, "F:ひき肉|豚ひき肉"]
      - [add, "A:味噌", "A:砂糖", "A:みりん", "A:酒", "A:水"]
      - [simmer]
    dropped: [comment, comment]  # ※ advice note; serving suggestion
