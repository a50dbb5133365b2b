# ちぎり入れる takes the first verb: cut; 溶かし入れる: dissolve
rule: "3a.4 chigiri-ireru compound"
recipe: |
  キャベツの味噌汁
  [ingredients]
  キャベツ 2枚
  だし 400ml
  味噌 大さじ2
  [steps]
  1. 鍋にだしを入れて火にかけ、キャベツをちぎり入れる。
  2. キャベツがしんなりしたら、味噌を溶かし入れる。
expect:
  - n: 1
    tasks:
      - [add, "E:鍋", "A:だし"]
      - [heat]
      - [cut, "F:キャベツ"]
  - n: 2
    tasks:
      - [dissolve, "A:味噌"]                       # the state clause gives no task and its food is not coded
