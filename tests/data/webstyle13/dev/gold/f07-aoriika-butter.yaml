# Gold for f07-aoriika-butter.txt (webstyle13, writer f: an angler's / hunter's blog; written and annotated blind from
# the spec; CC0-1.0). Recipe data, steps ①…⑩.
id: f07-aoriika-butter
recipe: f07-aoriika-butter.txt
steps:
  - n: 1
    excluded: comment                 # an anecdote
  - n: 2
    tasks:
      - [trim, "F:イカ|アオリイカ"]   # 外す (section 3, trim); ワタと足: parts removed, not coded
      - [trim]                        # 軟骨を取り除く
      - [wash, "A:流水"]              # ? 流水 typed A; 胴の中: a part, not coded
  - n: 3
    tasks:
      - [trim]                        # エンペラを外す
      - [peel]                        # 皮をむく
      - [wipe, "T:キッチンペーパー"]
  - n: 4
    tasks:
      - [cut]                         # 切り目を入れる; 格子状: a shape
      - [cut]                         # 一口大: a size
      - [trim]                        # ? 足は…目とくちばしを取り: the topic 足 is a part of the squid, not coded as a food
      - [cut]                         # 切り分ける; 2本ずつ: not S
  - n: 5
    tasks:
      - [cut, "F:エリンギ"]
      - [cut, "F:ピーマン"]
      - [cut, "F:にんにく"]
  - n: 6
    tasks:
      - [add, "E:フライパン", "A:サラダ油", "F:にんにく"]
      - [heat, "C:low"]               # 弱火にかける
      - [heat, "C:medium"]            # 中火にする; 香りが立ったら: a state (rule 2b)
      - [stir_fry, "F:エリンギ", "F:ピーマン"]
  - n: 7
    tasks:
      - [add, "F:イカ|アオリイカ"]
      - [stir_fry, "C:high", "S:1分"]
    dropped: [comment]                # ? advice with a reason (炒めすぎると…ので…だけ): 火を通す inside advice, not an instruction
  - n: 8
    tasks:
      - [sprinkle, "A:酒"]            # 振る
      - [add, "A:バター", "A:醤油"]
      - [mix]                         # 絡める; 全体に: no code
  - n: 9
    tasks:
      - [heat_off]
      - [sprinkle, "A:黒こしょう"]
      - [transfer, "U:皿"]
  - n: 10
    excluded: comment                 # boasting
