# Gold for a02-hoikoro.txt (written for this project, CC0-1.0; annotated blind from the spec).
id: a02-hoikoro
recipe: a02-hoikoro.txt
steps:
  - n: 1
    tasks:
      - [boil, "E:鍋", "A:お湯"]
      - [add, "F:豚バラ肉|豚バラかたまり肉"]
      - [parboil, "C:medium", "S:20分"]  # the weaker-medium heat is medium
      - [skim, "T:お玉"]  # ? scoop-take compound: its first verb has no operation, the compound means the listed scum-removal (rule 4)
    dropped: [not-procedure, comment]  # heading fused by a space; the quote running over two sentences
  - n: 2
    tasks:
      # the boiled-up clause restates the parboil that ended step 1 (rule 13): no task
      - [heat_off]
      - [rest, "F:茹で汁"]  # ? the cooking liquid named as the place of cooling: F code of the task (rule 5)
      # the cooled clause restates the rest just instructed: no task
      - [transfer]
      - [cut]
    dropped: [comment, comment, comment]
  - n: 3
    tasks:
      - [trim, "F:キャベツ"]
      - [cut]
      - [trim, "F:ピーマン"]
      - [cut]
      - [cut, "F:長ねぎ"]
      - [cut, "F:にんにく", "F:しょうが"]  # one coordinated object, one task
      - [mix, "U:器", "A:甜麺醤", "A:豆板醤", "A:酒", "A:しょうゆ", "A:砂糖"]  # group named by its header name, raw items: expands in list order
    dropped: [not-procedure, comment, comment, comment, comment]
  - n: 4
    tasks:
      - [heat, "E:フライパン", "A:サラダ油"]
      - [add, "F:キャベツ"]
      - [bake, "C:high", "S:1分"]  # bake-fix compound takes its first verb (rule 4)
      - [transfer, "U:ザル"]
      - [drain]  # ? noun + suru oil-draining form taken as the listed drain-oil verb
    dropped: [not-procedure, comment, comment, comment, comment]
  - n: 5
    tasks:
      - [add, "E:フライパン", "A:ごま油"]
      - [transfer, "F:@2|豚肉"]  # line-up-and-put-in compound takes its first verb (rule 4)
      - [bake, "C:medium", "S:じっくり"]
      - [add, "F:にんにく", "F:しょうが", "F:長ねぎ"]  # adverb inside the state clause is not coded (rule 11)
      - [stir_fry]
      - [add, "F:ピーマン"]
      - [stir_fry, "S:30秒"]
    dropped: [not-procedure, conditional, comment, comment]
  - n: 6
    tasks:
      - [add, "F:@4|キャベツ"]
      - [pour, "F:合わせ調味料"]  # ? bare group name used after the group was mixed in step 3: the mixture, an intermediate product (F), not the raw items
      - [stir_fry, "C:high", "S:一気に"]
      - [heat_off]
      - [transfer, "U:器"]
    dropped: [not-procedure, not-procedure, comment, comment]  # heading after a full-width space; the finished line; two quotes
  - n: 7
    excluded: reference  # pointer to another recipe by ID
