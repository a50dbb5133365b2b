# Gold for h04-okonomiyaki.txt (webstyle4, writer h: home cook; written and annotated blind from the spec; CC0-1.0).
id: h04-okonomiyaki
recipe: h04-okonomiyaki.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:キャベツ"]    # coarse-mince noun with elided verb, parallel construction (rule 4)
      - [cut, "F:青ねぎ"]
      - [cut, "F:紅しょうが"]  # 粗く is the size of a cut, not S (rule 7)
      - [peel, "F:長いも"]
      - [grate]
    dropped: [comment]   # ? conditional-looking advice with no operation verb (glove-wearing): comment (NOTES 5)
  - n: 2
    tasks:
      - [add, "U:ボウル|ボール", "F:薄力粉", "A:だし汁"]
      - [mix, "T:泡立て器"]   # the until-smooth clause is a state clause
  - n: 3
    tasks:
      - [crack, "F:卵"]       # crack-in compound (rule 4)
      - [add, "F:長いも"]
      - [mix]                 # さらに is a sequence word, not S (rule 7)
      - [add, "F:キャベツ", "F:天かす", "F:紅しょうが", "F:青ねぎ"]
      - [mix, "T:ヘラ", "S:さっくり"]   # the make-it-hold-air verb is not in the table: no task
    dropped: [comment]
  - n: 4
    tasks:
      - [heat, "E:ホットプレート", "S:200℃"]
      - [add, "A:サラダ油"]
      - [transfer, "F:生地"]   # 半量 is a quantity and 丸く a shape: not coded (NOTES 12)
      - [sprinkle, "F:えび|むきえび"]
      - [transfer, "F:豚肉|豚バラ薄切り肉"]   # 3枚 is a quantity, not a count S
  - n: 5
    tasks:
      - [bake, "S:5分"]
      # browned clause restates the bake (rule 2a)
      - [flip, "T:フライ返し"]   # 2本 is a quantity; the quoted shout belongs to its sentence (rule 1)
    dropped: [comment]   # ? reassurance that mentions the shape verb but instructs nothing (NOTES 5)
  - n: 6
    tasks:
      - [cover]
      - [bake, "C:low", "S:5分"]
      - [flip]                 # ? もう一度 read as a sequence word (like 再び), not a count S (NOTES 13)
      - [bake, "S:2分"]
  - n: 7
    tasks:
      - [transfer, "U:皿"]
      - [pour, "A:ソース|お好み焼きソース", "A:マヨネーズ"]
      - [sprinkle, "F:かつお節", "F:青のり"]   # 〜ば完成 closes a sentence with actions: kept
      - [bake, "F:生地"]       # ? "bake the rest the same way": one bake task on the batter; 残り is a quantity (NOTES 12)
