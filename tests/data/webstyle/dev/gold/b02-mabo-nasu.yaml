# Gold for b02-mabo-nasu.txt (written for this project, CC0-1.0). One step a line.
id: b02-mabo-nasu
recipe: b02-mabo-nasu.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:なす"]  # compound 切り落とす: first verb's operation (rule 4); the removed ヘタ is not coded
      - [cut]
      - [cut, "F:皮目|なす"]  # ? 切り込みを入れる taken as cut (idiom like 包丁を入れる); 皮目 is a part of the aubergine named as the destination (rule 5), coded like 白身|卵; 細かく/斜めに describe the cut, not S
      - [cut]
  - n: 2
    tasks:
      - [cut, "F:長ねぎ", "F:しょうが", "F:にんにく"]
  - n: 3
    tasks:
      - [add, "E:フライパン", "A:サラダ油"]
      - [heat, "C:medium"]
      - [transfer, "F:なす"]  # 並べ入れる takes its first verb (rule 4)
      - [bake, "S:3分"]  # しんなりするまで is a state clause: no task
      - [transfer]
  - n: 4
    tasks:
      - [add, "E:フライパン", "A:サラダ油"]
      - [stir_fry, "F:しょうが", "F:にんにく", "A:豆板醤", "C:low"]
      - [add, "F:豚ひき肉"]
      - [stir_fry, "C:medium"]
  - n: 5
    tasks:
      - [add, "F:長ねぎ", "A:水", "A:鶏ガラスープの素", "A:しょうゆ", "A:砂糖", "A:甜麺醤"]  # group (A) expands in list order
      - [boil]
      - [add, "F:なす"]
      - [simmer, "S:2分"]
  - n: 6
    tasks:
      - [heat_off]
      - [pour, "F:片栗粉", "A:水"]  # ? 水溶き片栗粉 is a named group here (header line with indented items), so it expands to its members
      - [heat, "C:medium"]
      - [mix]
      - [simmer]
    dropped: [conditional]  # 〜ようなら: optional, judgement-dependent
  - n: 7
    tasks:
      - [pour, "A:ごま油"]
      - [transfer, "U:器"]
    dropped: [comment]  # the ※ note is a tip with no operation
