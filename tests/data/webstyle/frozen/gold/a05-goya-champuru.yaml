# Gold for a05-goya-champuru.txt (written for this project, CC0-1.0; annotated blind from the spec).
id: a05-goya-champuru
recipe: a05-goya-champuru.txt
steps:
  - n: 1
    tasks:
      - [wrap, "F:豆腐|木綿豆腐", "T:キッチンペーパー"]  # ? paper wrapped round tofu to blot it: T by the sheets rule
      - [transfer, "U:耐熱皿"]
      - [microwave, "E:電子レンジ", "S:2分"]  # ? put-in-the-microwave idiom (the hang verb is not pour here); wattage in brackets is no code
      - [cover]  # the weight verb is listed under cover
      - [rest, "S:10分"]
      - [drain, "S:しっかり"]
    dropped: [not-procedure, comment]  # heading fused by a space; the quote
  - n: 2
    tasks:
      - [cut, "F:ゴーヤ"]
      - [trim, "T:スプーン"]  # ? scrape-take compound: first verb not in the table, the compound means the listed seed-removal
      - [cut]  # ? katakana slice + suru taken as cut (rule 15)
      - [sprinkle, "A:塩"]
      - [knead, "S:軽く"]
      - [rest, "S:10分"]
      - [drain, "S:ぎゅっと"]  # the water that came out is what drain removes: not coded (rule 6)
      - [wash, "S:さっと"]
      - [drain]  # a wash lies between: not a restatement
    dropped: [not-procedure, comment]
  - n: 3
    tasks:
      - [cut, "F:豚肉|豚バラ薄切り肉"]
      - [heat, "E:フライパン", "A:サラダ油"]
      - [stir_fry, "F:豚肉|豚バラ薄切り肉"]
      - [sprinkle, "A:塩", "A:こしょう"]
      - [transfer]
      - [crack, "U:ボウル", "F:卵"]  # crack-loosen compound takes its first verb (rule 4)
    dropped: [not-procedure]
  - n: 4
    tasks:
      - [cut, "F:豆腐|木綿豆腐"]  # tearing is listed under cut; the hand is not a tool code
      - [add, "E:フライパン"]
      - [bake]  # until-browned clause restates the bake (rule 2a)
    dropped: [not-procedure, comment]
  - n: 5
    tasks:
      - [add, "F:ゴーヤ"]
      - [stir_fry, "S:2分"]
      - [add, "F:@3|豚肉"]
      - [add, "A:和風だしの素", "A:しょうゆ", "A:酒"]
      - [stir_fry]
      - [pour, "F:溶き卵|卵"]
      - [heat_off]  # half-set clause is a state: the egg there is not coded
    dropped: [not-procedure]
  - n: 6
    tasks:
      - [transfer, "U:器"]
      - [transfer, "F:かつお節"]  # ? bonito flakes typed F (a food topping, not a seasoning in the A list)
    dropped: [comment]
