# Gold for k08-onion-dressing.txt (webstyle5, writer k: video-recipe / curation site; written and annotated blind
# from the spec; CC0-1.0). Each line is a step.
id: k08-onion-dressing
recipe: k08-onion-dressing.txt
steps:
  - n: 1
    tasks:
      - [grate, "F:新玉ねぎ|玉ねぎ"]
  - n: 2
    tasks:
      - [add, "U:耐熱容器|容器", "F:@1"]
      # ? ラップをせずに (without covering) is a negated operation: no cover task (NOTES 10)
      - [microwave, "E:電子レンジ", "S:1分30秒"]
      - [rest]                     # 粗熱を取る
  - n: 3
    tasks:
      - [add, "U:ボウル|ボール", "A:しょうゆ", "A:酢", "A:砂糖", "A:サラダ油", "F:レモン汁"]   # group （A）; a juice is F
      - [mix, "T:泡立て器", "S:よく"]   # ? until-the-sugar-dissolves: an until clause describes the mix's end, no dissolve task (NOTES 9)
  - n: 4
    tasks:
      - [add, "F:@3", "F:@2"]      # a reference as a destination is an F code
      - [mix]                      # さらに: sequence, no code
      - [rest, "E:冷蔵庫", "S:30分"]
  - n: 5
    tasks:
      - [cut, "F:レタス"]          # 食べやすい大きさに: size, not S
      - [marinate, "A:冷水|水", "S:5分"]
      - [drain, "S:しっかり"]      # 水気 not coded (rule 6)
  - n: 6
    tasks:
      - [cut, "F:きゅうり"]
      - [trim, "F:ミニトマト"]     # ヘタを取る
      - [cut]
  - n: 7
    tasks:
      - [transfer, "U:器", "F:@5", "F:@6"]   # 盛り合わせる: the first verb decides (rule 4)
      - [pour, "F:@4"]
    dropped: [comment]             # ※ storage remark (NOTES 5)
