# Gold for c11-oyakodon.txt (batch A, written and annotated blind from the spec; CC0-1.0).
id: c11-oyakodon
recipe: c11-oyakodon.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:鶏肉|鶏もも肉"]  # cut-off compound (rule 4); the removed skin and fat are not coded
      - [cut]
      - [cut, "F:玉ねぎ"]  # parallel construction with an elided verb (rule 4)
      - [cut, "F:三つ葉"]
  - n: 2
    tasks:
      - [crack, "F:卵", "U:ボウル|ボール"]  # break-and-loosen compound takes the first verb (rule 4)
    dropped: [comment]
  - n: 3
    tasks:
      - [add, "E:フライパン", "A:水", "A:めんつゆ", "A:砂糖", "A:みりん"]  # group by name (its materials)
      - [heat, "C:medium"]
      - [boil]
      - [add, "F:鶏肉|鶏もも肉", "F:玉ねぎ"]
  - n: 4
    tasks:
      - [simmer, "S:3〜4分"]  # cooked-through clause is a state; its food is not coded
      - [flip]  # turn top and bottom
    dropped: [conditional]  # ※ the "if it has boiled down" alternative
  - n: 5
    tasks:
      - [pour, "F:溶き卵|卵"]  # the beaten-egg noun is a food noun, not a mix task
      - [cover]
      - [simmer, "C:low", "S:30秒"]
  - n: 6
    tasks:
      - [cover]  # lid off
      - [pour, "F:卵"]
      - [sprinkle, "F:三つ葉"]
      - [heat_off]  # sequence word not S
    dropped: [comment]
  - n: 7
    tasks:
      - [transfer, "U:どんぶり|丼", "F:ご飯"]
      - [transfer, "F:@6", "E:フライパン"]  # slide-off manner clause: verb not in the table
    dropped: [conditional]  # only action optional (rule 8)
