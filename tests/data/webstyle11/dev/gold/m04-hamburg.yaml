# Gold for m04-hamburg.json (webstyle11, writer m: a meal-kit instruction card; written and annotated blind from the
# spec; CC0-1.0). JSON-LD, recipeInstructions a list of plain strings; 【】 titles fused to the first sentence.
id: m04-hamburg
recipe: m04-hamburg.json
steps:
  - n: 1
    tasks:
      - [transfer, "E:冷蔵庫", "F:ハンバーグだね"]   # ? 取り出す with the refrigerator as the source
      - [rest, "S:10分"]              # 置く with a duration (rule 11)
    dropped: [not-procedure]          # 【準備】
  - n: 2
    tasks:
      - [transfer, "F:ブロッコリー|緑袋", "U:耐熱皿"]   # のせる
      - [cover, "U:ラップ", "S:ふんわり"]   # ? ラップをする with the sheet coded U and ふんわり as S (webstyle10 NOTES 16)
      - [microwave, "E:電子レンジ", "S:1分30秒"]   # (500W) not S
    dropped: [not-procedure]          # ? 【ブロッコリー】 a heading naming the food the step prepares
  - n: 3
    tasks:
      - [add, "E:フライパン", "A:サラダ油"]
      - [heat, "C:medium"]
      - [transfer, "F:ハンバーグだね"]   # 並べる
      - [bake, "S:3分"]
    dropped: [not-procedure]          # 【焼く】
  - n: 4
    tasks:
      - [flip, "T:フライ返し"]        # 焼き色がついたら: a state
      - [add, "A:水"]
      - [cover]                       # すぐに: not S
  - n: 5
    tasks:
      - [bake, "C:low", "S:8分"]
    dropped: [no-cooking]             # a skewer check (刺す has no row)
  - n: 6
    tasks:
      - [cover]                       # 蓋を取る
      - [add, "A:デミグラスソース|茶袋"]   # ? a bought sauce typed A
      - [mix, "F:ハンバーグ|ハンバーグだね"]   # 絡めながら; ハンバーグに: a food as destination (rule 5)
      - [simmer, "S:2分"]
    dropped: [not-procedure]          # 【ソース】
  - n: 7
    tasks:
      - [transfer, "U:器", "F:ハンバーグ|ハンバーグだね"]
      - [pour, "E:フライパン", "F:@3", "A:ソース|デミグラスソース"]   # ? 3のフライパン (rule 10: the container plus F:@3) in a relative clause with no row; the sauce was added in 6
      - [serve, "F:ブロッコリー"]
  - n: 8
    dropped: [comment, conditional]   # ? a ※ safety note (rule 8); 〜場合は…焼いてください
  - n: 9
    excluded: comment                 # ? a time guide placed as a step (not-procedure the other candidate)
