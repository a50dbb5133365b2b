# Gold for a20-oyakodon.txt (written for this project, CC0-1.0; annotated blind from the spec).
id: a20-oyakodon
recipe: a20-oyakodon.txt
steps:
  - n: 1
    tasks:
      - [trim, "F:鶏肉|鶏もも肉"]  # skin and fat are what is removed: not coded
      - [cut]
      - [cut, "F:玉ねぎ"]
      - [cut, "F:三つ葉"]
    dropped: [not-procedure]  # heading after a full-width space
  - n: 2
    tasks:
      - [crack, "U:器", "F:卵"]  # crack-in compound (rule 4)
      - [mix, "T:菜箸", "S:軽く"]
    dropped: [comment]
  - n: 3
    tasks:
      - [add, "E:フライパン", "A:だし汁", "A:しょうゆ", "A:みりん", "A:砂糖"]  # header 【★割り下】: the mark ★ names the group
      - [heat, "C:medium"]
      - [boil]
      - [add, "F:玉ねぎ", "F:鶏肉|鶏もも肉"]
      - [cover]
      - [simmer, "S:5分"]
      - [flip, "F:鶏肉|鶏もも肉"]  # the halfway word is no S
    dropped: [not-procedure]
  - n: 4
    tasks:
      - [pour, "F:溶き卵|卵"]  # the cooked-through clause is a state
      - [cover]
      - [heat, "S:30秒"]
      - [add, "F:卵"]
      - [heat_off]
      - [cover]
      - [rest, "S:1分"]  # steam-rest verb is rest
    dropped: [not-procedure]
  - n: 5
    tasks:
      - [transfer, "U:丼", "F:ご飯"]
      - [transfer, "F:@4", "E:フライパン"]  # the slide-like manner clause has no operation: its pan attaches to the next task
      - [sprinkle, "F:三つ葉"]
    dropped: [comment]
