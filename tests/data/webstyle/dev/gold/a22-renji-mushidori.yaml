# Gold for a22-renji-mushidori.txt (written for this project, CC0-1.0; annotated blind from the spec).
id: a22-renji-mushidori
recipe: a22-renji-mushidori.txt
steps:
  - n: 1
    tasks:
      - [trim, "F:鶏むね肉"]  # the skin is what is removed
      - [cut, "F:身|鶏むね肉", "T:包丁"]  # ? make-an-incision idiom is cut (like the listed knife-in idiom), not add; the flesh as a destination food part
      # making the thickness even: verb not in the table
    dropped: [comment]
  - n: 2
    tasks:
      - [add, "U:耐熱容器", "F:鶏肉|鶏むね肉"]
      - [knead, "A:砂糖", "A:塩"]
      - [sprinkle, "A:酒"]
      - [rest, "S:10分"]
    dropped: [comment]
  - n: 3
    tasks:
      - [cover, "U:ラップ", "S:ふんわり"]  # ? film-hang idiom means the listed film-cover (the hang verb is not pour here)
      - [microwave, "E:電子レンジ", "S:3分"]  # microwave-heat is microwave; the wattage in brackets is no code
      - [transfer]
      - [flip]  # upside-down word is no code
      - [cover, "U:ラップ"]
      - [microwave, "E:レンジ", "S:2分"]
    dropped: [conditional]  # the if-still-pink sentence
  - n: 4
    tasks:
      - [rest, "S:5分"]  # put with a duration, inside the oven chamber (no code)
      - [heat]  # ? cook-through with residual heat: the residual-heat word is not the preheat C code
      - [rest]  # cooled-down clause after a heat: a task again (rules 3, 13)
      - [cut]  # the split-by-hand verb is listed under cut; the hand is no tool
    dropped: [comment]
  - n: 5
    tasks:
      - [cut, "F:長ねぎ"]
      - [mix, "U:ボウル", "F:長ねぎ", "A:ごま油", "A:しょうゆ", "A:酢", "F:おろししょうが"]  # group ねぎだれ named as its ingredients
      - [transfer, "U:器", "F:蒸し鶏"]  # the steamed chicken: intermediate product, coded as written
      - [pour, "F:たれ"]  # the sauce just made (not the group's name): intermediate, F
    dropped: [comment]
