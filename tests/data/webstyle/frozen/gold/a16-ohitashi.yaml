# Gold for a16-ohitashi.txt (written for this project, CC0-1.0; annotated blind from the spec).
id: a16-ohitashi
recipe: a16-ohitashi.txt
steps:
  - n: 1
    tasks:
      - [wash, "F:ほうれん草", "A:流水", "S:よく"]  # wash-away compound takes its first verb (rule 4); ? running water typed A (water); the root end is a place, not a food part
    dropped: [comment]  # the carefully-at-the-roots remark, verb elided and no food
  - n: 2
    tasks:
      - [boil, "E:鍋", "A:お湯"]
      - [add, "A:塩"]
      - [add, "F:ほうれん草"]
      - [parboil, "S:1分"]
  - n: 3
    tasks:
      # boiled-up clause restates the parboil that ended step 2 (rule 13)
      - [transfer, "A:冷水"]  # take-into verb
      - [drain, "S:ぎゅっと"]
      - [cut]
  - n: 4
    tasks:
      - [mix, "A:しょうゆ", "A:だし汁"]  # relative clause of the group ◎; its head noun (the inside) is no food
      - [marinate, "F:ほうれん草", "S:5分"]
      - [drain, "S:軽く"]
      - [transfer, "U:器"]
      - [transfer, "F:かつお節"]  # ? bonito flakes typed F
    dropped: [comment]
