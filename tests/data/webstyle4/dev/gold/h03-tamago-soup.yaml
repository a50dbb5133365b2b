# Gold for h03-tamago-soup.txt (webstyle4, writer h: home cook; written and annotated blind from the spec; CC0-1.0).
id: h03-tamago-soup
recipe: h03-tamago-soup.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:長ねぎ"]
      - [crack, "F:卵", "U:ボウル|ボール"]   # crack-and-loosen compound: the first verb (rule 4)
  - n: 2
    tasks:
      - [add, "E:鍋", "A:水"]
      - [boil]
      - [add, "A:鶏ガラスープの素", "F:春雨"]
      - [simmer, "S:3分"]
  - n: 3
    tasks:
      - [season, "A:しょうゆ", "A:塩", "A:こしょう"]
      - [pour, "F:水溶き片栗粉"]
      # the thicken verb (とろみをつける) is not in the table: no task
  - n: 4
    tasks:
      - [boil]   # the task before is a pour, so the re-boil clause is a task (rules 3, 13)
      - [pour, "F:溶き卵|卵", "S:少しずつ"]   # pour-in compound (rule 4)
      # the float-up clause is a state clause: no task, its adverb not coded
      - [heat_off]
    dropped: [comment]
  - n: 5
    tasks:
      - [add, "F:長ねぎ"]
      - [pour, "A:ごま油"]
      - [transfer, "U:器"]   # the serve-into-a-bowl verb (よそう) is transfer by rule 15, as 盛る
    dropped: [comment]
