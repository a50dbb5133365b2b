# Gold for a19-tomato-salad.txt (written for this project, CC0-1.0; annotated blind from the spec).
id: a19-tomato-salad
recipe: a19-tomato-salad.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:新玉ねぎ"]  # along-the-grain is a cut direction, not S
      - [marinate, "A:水", "S:10分"]
      - [wipe, "T:キッチンペーパー", "S:しっかり"]
    dropped: [comment]
  - n: 2
    tasks:
      - [trim, "F:トマト"]
      - [cut]
      - [cut, "F:大葉"]
  - n: 3
    tasks:
      - [add, "U:ボウル", "A:オリーブオイル", "A:酢", "A:しょうゆ", "A:砂糖", "A:塩"]
      - [mix, "T:泡立て器", "S:よく"]
      # the make-the-dressing clause: verb not in the table
      - [transfer, "U:器", "F:トマト", "F:玉ねぎ|新玉ねぎ"]
      - [pour, "F:ドレッシング"]  # the dressing made just before: intermediate product, F
      - [transfer, "F:大葉"]
    dropped: [comment]  # chilling-makes-it-better remark
