# Gold for a12-souffle-pancake.txt (written for this project, CC0-1.0; annotated blind from the spec).
id: a12-souffle-pancake
recipe: a12-souffle-pancake.txt
steps:
  - n: 1
    tasks:
      - [add, "U:ボウル"]  # ? separating the egg is not a listed operation (only into-florets is): no task, and its foods are not coded (rule 2b)
    dropped: [not-procedure, comment]
  - n: 2
    tasks:
      - [add, "U:ボウル", "F:黄身|卵", "F:牛乳", "F:ホットケーキミックス"]  # ? bowl named by its content: the bowl code plus the yolk as destination food (rule 5)
      - [mix, "T:泡立て器", "S:ぐるぐる"]
    dropped: [not-procedure, comment]
  - n: 3
    tasks:
      - [add, "F:白身|卵", "A:砂糖", "S:2回"]  # food part named alone: F with its ingredient
      - [whisk, "T:ハンドミキサー", "S:しっかり"]  # until-peaks clause is a state
    dropped: [not-procedure, comment]
  - n: 4
    tasks:
      - [add, "F:@2|生地", "F:メレンゲ", "S:3回"]  # the meringue is the intermediate product of step 3, named without a number
      - [mix, "T:ゴムベラ", "S:さっくり"]  # scoop-like manner clause: verb not in the table, no task
    dropped: [not-procedure]
  - n: 5
    tasks:
      - [heat, "E:フライパン", "C:medium"]
      - [add, "A:サラダ油", "S:薄く"]  # spread-oil idiom is add
      - [wipe, "T:キッチンペーパー"]  # the excess oil is what wipe removes: not coded (rule 6)
      - [heat, "C:low"]
      - [transfer, "F:生地", "T:お玉"]
      - [add, "A:水", "F:生地"]  # around-the-batter: food named as destination (rule 5)
      - [cover]
      - [bake, "C:low", "S:3分"]
    dropped: [not-procedure, no-cooking]  # the wish-it-tasty sentence (as the paper's example)
  - n: 6
    tasks:
      - [cover]  # lid-take
      - [transfer, "F:生地"]  # the pile-on verb is transfer
      - [flip, "T:フライ返し", "S:そっと"]
      - [add, "A:水"]  # a little water: quantity, not S
      - [cover]
      - [bake, "S:3分"]
      - [transfer, "U:お皿"]
      - [serve, "A:バター", "A:メープルシロップ"]  # group named by its header name, never mixed: expands in list order
    dropped: [not-procedure, comment]
