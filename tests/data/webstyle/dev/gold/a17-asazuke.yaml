# Gold for a17-asazuke.txt (written for this project, CC0-1.0; annotated blind from the spec).
id: a17-asazuke
recipe: a17-asazuke.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:きゅうり"]  # cut-off compound (rule 4); the two ends are what is cut off, no food code
      - [peel, "T:ピーラー"]  # ? the in-stripes word is the pattern of the peel (like a cut shape), not S
      - [cut]
    dropped: [comment]
  - n: 2
    tasks:
      - [add, "U:ポリ袋", "F:きゅうり", "A:塩"]
      - [knead, "S:軽く"]
      - [rest, "S:5分"]  # put with a duration (rule 11); the about-word is no part of it
      # throwing away the liquid is not in the table: no task
    dropped: [comment]
  - n: 3
    tasks:
      - [add, "A:白だし", "A:砂糖", "A:輪切り唐辛子"]  # group A; the cut word inside the chilli's name is no operation
      # pressing out the air and closing the bag: verbs not in the table
      - [marinate, "E:冷蔵庫", "S:30分"]  # ? the refrigerator typed E (a large appliance that stays put)
      - [rest]  # flavours-blended intransitive clause after a marinate: a task (rule 14)
    dropped: [comment]
