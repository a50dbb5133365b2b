# Gold for a13-hamburg.txt (written for this project, CC0-1.0; annotated blind from the spec).
id: a13-hamburg
recipe: a13-hamburg.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:玉ねぎ"]
      - [heat, "E:フライパン", "A:サラダ油"]
      - [stir_fry, "F:玉ねぎ", "C:medium", "S:5分"]  # lightly-coloured clause is a state: its adverb is not coded (rule 11)
      - [transfer, "U:バット"]  # the spread-out verb is transfer
      - [rest, "S:しっかり"]
    dropped: [not-procedure, comment, comment, comment, comment]
  - n: 2
    tasks:
      - [marinate, "F:パン粉", "F:牛乳"]
    dropped: [not-procedure]
  - n: 3
    tasks:
      - [add, "U:ボウル", "F:ひき肉|合いびき肉", "A:塩"]
      - [knead, "S:しっかり"]  # knead-mix compound takes its first verb (rule 4); the hand is not a tool code
      - [add, "F:卵", "A:こしょう", "A:ナツメグ", "F:@1|玉ねぎ", "F:@2|パン粉"]
      - [mix, "S:ムラなく"]  # the until-even clause is a state
    dropped: [not-procedure, comment, comment]
  - n: 4
    tasks:
      - [cut, "F:タネ"]  # ? division into four equal parts taken as cut (as puripuri-4)
      - [spread, "A:サラダ油", "S:薄く"]  # on-the-hands is no code; slapping out the air: verbs not in the table
      - [shape]
      # the make-a-dent verb is not in the table: its finger and adverb have no later task
    dropped: [not-procedure, comment, comment]
  - n: 5
    tasks:
      - [add, "E:フライパン", "A:サラダ油"]
      - [heat, "C:medium"]
      - [transfer, "F:タネ"]
      - [bake, "S:2分"]  # browned clause restates the bake (rule 2a)
      - [flip, "T:フライ返し"]
      - [pour, "A:酒"]
      - [cover]
      - [bake, "C:low", "S:7〜8分"]  # steam-bake form is bake
    dropped: [not-procedure, comment, comment, comment]
  - n: 6
    tasks:
      # the baked clause restates the bake that ended step 5 (rule 13); the conditional sentence between gives no task
      - [transfer, "U:お皿"]
    dropped: [not-procedure, not-procedure, conditional, comment]  # heading; the doneness check (as puripuri-6); if-red; quote
  - n: 7
    tasks:
      - [wipe, "E:フライパン", "F:@5", "T:キッチンペーパー"]  # container named with a reference: its code plus @5 (rule 10); the fat is not coded
      - [add, "A:ケチャップ", "A:ウスターソース", "A:バター"]  # the sauce-ingredients phrase names the group
      - [heat, "C:medium"]
      - [dissolve, "A:バター"]  # intransitive melt clause (rule 14)
      - [boil, "S:ふつふつ"]  # ? manner adverb inside a temporal clause whose verb is an operation: coded on that task
      - [mix, "T:木べら"]
      - [simmer, "S:1分"]
    dropped: [not-procedure, comment]
  - n: 8
    tasks:
      - [pour, "F:@6|ハンバーグ", "F:ソース"]  # ? bare group name after the sauce was made in step 7: the intermediate product (section 1), not the raw items
      - [parboil, "F:ブロッコリー"]  # optional clause in a sentence with another action is kept (rule 8)
      - [serve, "F:ブロッコリー"]
    dropped: [not-procedure, reference, comment, comment, comment]
