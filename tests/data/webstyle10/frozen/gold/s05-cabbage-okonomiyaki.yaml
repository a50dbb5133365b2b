# Gold for s05-cabbage-okonomiyaki.json (webstyle10, writer s: a one-pan single-portion post; written and annotated
# blind from the spec; CC0-1.0). JSON-LD, recipeInstructions a list of plain strings.
id: s05-cabbage-okonomiyaki
recipe: s05-cabbage-okonomiyaki.json
steps:
  - n: 1
    tasks:
      - [cut, "F:キャベツ"]           # せん切り (the verb elided); 粗めの: not S
    dropped: [conditional]            # 〜ならスライサーでも: an alternative
  - n: 2
    tasks:
      - [add, "U:ボウル", "F:薄力粉", "A:水"]
      - [mix]                         # ダマがなくなるまで: a state
  - n: 3
    tasks:
      - [crack, "F:卵"]               # 割り入れる
      - [mix]
      - [add, "F:キャベツ", "F:天かす"]
      - [mix, "S:ざっくり"]           # ? ざっくり as S
  - n: 4
    tasks:
      - [add, "E:フライパン", "A:油|サラダ油"]   # 油をひく
      - [heat, "C:medium"]
      - [pour, "F:生地"]              # 流す
      - [shape]                       # 形を整える; 丸く: not S
  - n: 5
    tasks:
      - [transfer, "F:豚バラ|豚バラ薄切り"]   # 並べる; 上に: no code
      - [bake, "S:4分"]
  - n: 6
    tasks:
      - [flip, "T:フライ返し"]        # 2本使って: 使う has no row, its T word attaches to the next task (rule 5); えいっと: no code
    dropped: [conditional]            # 〜なければ皿を使ってもOK
  - n: 7
    tasks:
      - [cover]
      - [bake, "C:low", "S:5分", "S:じっくり"]
  - n: 8
    tasks:
      - [flip]                        # 返す; もう一度: not S
      - [bake, "S:1分"]
      - [transfer, "U:皿"]            # 取り出す
  - n: 9
    tasks:
      - [spread, "A:ソース|お好みソース", "A:マヨ|マヨネーズ"]   # 塗る
      - [transfer, "F:かつお節"]      # のせる; できあがり in the same sentence
