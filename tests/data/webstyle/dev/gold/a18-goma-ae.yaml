# Gold for a18-goma-ae.txt (written for this project, CC0-1.0; annotated blind from the spec).
id: a18-goma-ae
recipe: a18-goma-ae.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:ブロッコリー"]  # into-florets form is listed under cut
      - [peel, "F:茎|ブロッコリー", "S:厚めに"]  # ? the stalk named alone as a food part: F with its ingredient (puripuri-7's stalk-part phrase had a part noun as head instead)
      - [cut]
    dropped: [comment]
  - n: 2
    tasks:
      - [boil, "E:鍋", "A:お湯"]
      - [add, "A:塩"]  # not in the ingredient list; coded as written
      - [parboil, "F:ブロッコリー", "S:2分"]
      - [drain, "U:ザル"]
      - [rest]
    dropped: [comment]
  - n: 3
    tasks:
      - [mix, "U:ボウル", "F:すりごま", "A:砂糖", "A:しょうゆ"]  # group 和え衣 named as its ingredients
      - [drain, "F:ブロッコリー", "S:よく"]  # relative clause (rule 12)
      - [add, "F:ブロッコリー"]
      - [mix]
    dropped: [comment, comment]
