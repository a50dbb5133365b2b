# Gold for k02-cabbage-tuna-salad.txt (webstyle7, writer k: recipe-video site captions; written and annotated blind
# from the spec; CC0-1.0). One step a line; step 8 is only a ポイント line.
id: k02-cabbage-tuna-salad
recipe: k02-cabbage-tuna-salad.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:キャベツ"]          # ちぎる; the hands are no tool; 一口大 is a size
  - n: 2
    tasks:
      - [add, "U:ポリ袋", "F:キャベツ", "A:塩|塩（塩もみ用）"]
      - [knead, "S:軽く"]           # もむ; 袋の上から only locates (NOTES 11)
  - n: 3
    tasks:
      - [rest, "S:5分"]             # そのまま: not S
      - [drain, "S:しっかり"]       # 絞る; 出てきた: 出る is a state verb; 水気 not coded (rule 6)
  - n: 4
    tasks:
      - [drain, "F:ツナ缶|ツナ缶（油漬け）|ツナ"]   # 油を切る
  - n: 5
    tasks:
      - [add, "U:ボウル|ボール", "F:@3", "F:@4", "A:ごま油", "A:鶏ガラスープの素", "F:おろしにんにく", "F:白いりごま|いりごま|ごま"]
      - [mix, "S:よく"]             # 和える
  - n: 6
    tasks:
      - [cut, "F:のり|焼きのり"]     # ちぎりながら (rule 2)
      - [add]                       # ? the object is written once, on the ながら clause's task
      - [mix, "S:さっと"]
  - n: 7
    tasks:
      - [transfer, "U:器"]
  - n: 8
    excluded: comment               # ポイント line: 〜と…楽しめます; its 加える is a later act
