# Gold for a14-tamagoyaki.txt (written for this project, CC0-1.0; annotated blind from the spec).
id: a14-tamagoyaki
recipe: a14-tamagoyaki.txt
steps:
  - n: 1
    tasks:
      - [crack, "U:ボウル", "F:卵"]  # crack-in compound (rule 4)
      - [add, "A:砂糖", "A:しょうゆ", "A:水", "A:塩"]  # group ☆ in list order
      - [mix, "T:菜箸", "S:しっかり"]
    dropped: [not-procedure, comment]  # heading fused with no separator; the cut-the-white tip
  - n: 2
    tasks:
      - [heat, "E:卵焼き器", "C:medium"]
      - [spread, "T:キッチンペーパー", "A:サラダ油", "S:薄く"]  # paper held in the hand as a tool: T
    dropped: [not-procedure]
  - n: 3
    tasks:
      - [pour, "F:卵液"]  # the egg mixture of step 1, an intermediate product
      - [transfer]  # spread-out verb
      - [crush, "T:菜箸"]  # the puffed-up relative clause has no operation; its head noun is no food
      - [wrap]  # half-set clause is a state
    dropped: [not-procedure]
  - n: 4
    tasks:
      - [wrap, "F:卵"]  # relative clause (rule 12)
      - [transfer, "F:卵"]  # the push-aside verb is transfer
      - [spread, "T:キッチンペーパー", "A:油|サラダ油"]
      - [pour, "F:卵液"]
      - [wrap, "F:卵"]  # relative clause; its main verb (lift) is not in the table, so the egg is coded only here
      - [pour, "T:菜箸", "F:卵液"]  # the chopsticks of the lift clause attach to the next task (rule 5)
      - [wrap]
      # repeat is not in the table: its once-more count has no later task
    dropped: [not-procedure]  # the from-the-second-round heading
  - n: 5
    tasks:
      # the finished-rolling clause restates the wrap that ended step 4 (rule 13)
      - [wrap, "U:ラップ"]  # film that wraps: U
      - [shape]
      - [rest]
      # the cooled-down clause restates the rest: no task
      - [cut]
      - [add, "U:お弁当箱"]  # ? pack-into verb read as the put-in verb (rule 15)
    dropped: [not-procedure, comment]
