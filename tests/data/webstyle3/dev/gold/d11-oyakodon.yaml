# Gold for d11-oyakodon.txt (batch B, written and annotated blind from the spec by helper H8; CC0-1.0).
id: d11-oyakodon
recipe: d11-oyakodon.txt
steps:
  - n: 1
    tasks:
      - [trim, "F:鶏肉|鶏もも肉"]
      - [cut]
      - [cut, "F:玉ねぎ"]
      - [cut, "F:三つ葉"]
  - n: 2
    tasks:
      - [crack, "F:卵", "U:ボウル"]
      - [mix, "T:菜箸", "S:軽く"]
  - n: 3
    tasks:
      - [add, "E:フライパン", "A:だし汁", "A:しょうゆ", "A:みりん", "A:砂糖"]   # the bracketed alternative gives no codes (rule 1)
      - [heat, "C:medium"]
      - [boil]
      - [add, "F:玉ねぎ"]
      - [simmer, "S:2分"]
  - n: 4
    tasks:
      - [add, "F:鶏肉|鶏もも肉"]
      - [flip, "S:ときどき"]
      - [simmer, "C:medium", "S:5分"]
  - n: 5
    tasks:
      # cooked-through clause: state, its food not coded
      # the let-it-run-down verb is not in the table: its tool attaches to the next task
      - [pour, "F:溶き卵|卵", "T:菜箸"]
      - [cover]
      - [heat, "S:30秒"]
  - n: 6
    tasks:
      - [cover]        # lid off
      - [pour, "F:溶き卵|卵"]
      - [cut, "F:三つ葉"]       # relative clause (rule 12)
      - [sprinkle, "F:三つ葉"]
      - [heat_off]
      - [cover]
      - [rest, "S:30秒"]
  - n: 7
    tasks:
      - [transfer, "U:どんぶり", "F:ご飯|温かいご飯"]
      - [transfer, "F:@6"]
