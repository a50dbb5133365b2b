# Gold for a15-okonomiyaki.txt (written for this project, CC0-1.0; annotated blind from the spec).
id: a15-okonomiyaki
recipe: a15-okonomiyaki.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:キャベツ"]
      - [peel, "F:長芋"]
      - [grate]
    dropped: [comment]
  - n: 2
    tasks:
      - [add, "U:ボウル", "F:薄力粉", "A:だし汁", "F:卵", "F:長芋", "F:天かす"]  # group 生地 named as its ingredients, in list order
      - [mix, "T:泡立て器", "S:よく"]  # until-no-lumps clause is a state
      - [add, "F:キャベツ"]
      - [mix, "S:ざっくり"]  # the purpose clause has no listed verb
    dropped: [comment]  # the ★POINT★ line: a tip, not a reference to a ★ group (the list has none)
  - n: 3
    tasks:
      - [heat, "E:ホットプレート", "S:200度"]
      - [add, "E:ホットプレート", "C:heated", "A:油|サラダ油", "S:薄く"]  # warmed directly before the cookware noun (rule 5)
      - [pour, "F:@2|生地"]
      - [transfer]  # spread-out verb; the diameter is a shape, not S
      - [transfer, "F:豚バラ肉|豚バラ薄切り肉"]
  - n: 4
    tasks:
      - [cover]
      - [bake, "S:5分"]  # browned-underneath clause restates the bake
      - [flip, "T:フライ返し", "S:一気に"]  # the count of turners is a quantity, not S
      - [cover]
      - [bake, "S:5分"]
    dropped: [comment]
  - n: 5
    tasks:
      - [flip]
      - [spread, "A:ソース|お好み焼きソース"]
      - [pour, "A:マヨネーズ"]
      - [sprinkle, "F:かつお節", "F:青のり"]  # ? bonito flakes and laver flakes typed F (foods, not seasonings of the A list)
    dropped: [comment]
