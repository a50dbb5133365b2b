# Gold for d08-hamburg.txt (batch B, written and annotated blind from the spec by helper H8; CC0-1.0).
# Steps are blocks separated by blank lines.
id: d08-hamburg
recipe: d08-hamburg.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:玉ねぎ"]
      - [add, "U:耐熱容器", "F:玉ねぎ", "A:バター"]
      - [cover, "U:ラップ", "S:ふんわりと"]   # covering wrap is U (section 1)
      - [microwave, "E:電子レンジ", "S:2分"]
      - [rest]
  - n: 2
    tasks:
      - [add, "U:ボウル", "F:パン粉", "F:牛乳"]
      # the soak-to-soften verb is not in the table: no task
  - n: 3
    tasks:
      - [add, "U:ボウル", "F:@2", "F:ひき肉|合いびき肉", "F:溶き卵", "A:塩", "A:こしょう", "A:ナツメグ"]  # container with a reference (rule 10); group A
      - [add, "F:@1|玉ねぎ"]
      - [knead, "S:よく"]     # knead-and-mix compound takes the first verb (rule 4)
    dropped: [comment]       # POINT line
  - n: 4
    tasks:
      # the repeated step number at the start of the text gives no code
      - [cut, "F:肉だね"]     # dividing into equal parts taken as cut (as puripuri-4 step 1)
      # the oil in the smear-on clause (verb not in the table) is a food of a no-task clause: not coded
      - [shape]
      - [shape, "S:軽く"]     # the adverb of the dent-making clause (verb not in the table) attaches to the next task
  - n: 5
    tasks:
      - [heat, "E:フライパン", "A:サラダ油", "C:medium"]
      - [transfer, "F:@4"]
      - [bake, "S:2分"]
      - [flip, "T:フライ返し"]
      - [add, "A:水"]
      - [cover]
      - [bake, "C:low", "S:8分"]
    dropped: [comment]       # コツ line
  - n: 6
    tasks:
      - [transfer, "F:ハンバーグ", "U:器"]
      - [wipe, "E:フライパン", "T:ペーパータオル"]
      - [add, "A:トマトケチャップ", "A:ウスターソース", "A:水"]   # group named by its name
      - [heat, "C:medium"]
      - [mix]
      - [simmer]
      # ? the boiled-down clause restates the simmer just instructed (same operation id): no task (rules 2a, 13)
      - [pour, "F:ハンバーグ"]   # the food named as a destination (rule 5)
      - [parboil, "F:ブロッコリー"]   # relative clause (rule 12)
      - [serve, "F:ブロッコリー", "F:ミニトマト"]
    dropped: [comment]       # credit line (rule 16)
