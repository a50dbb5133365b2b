# Gold for y5-shirokikurage-compote.json (webstyle14, writer y: a 薬膳 blogger; written and annotated blind from the
# spec; CC0-1.0). JSON-LD whose recipeIngredient strings carry their group INLINE as a prefix, 「（A）水 500ml」 (not a
# header line, not a one-character mark): read as members of group A (NOTES 11). HowToSteps `name`/`text`: the name is a
# title, not annotated.
id: y5-shirokikurage-compote
recipe: y5-shirokikurage-compote.json
steps:
  - n: 1
    tasks:
      - [marinate, "F:白きくらげ|白きくらげ（乾燥）", "A:水", "S:30分"]   # 浸ける; 戻す: no row; たっぷり: not S
      - [trim]                        # 石づきを取って
      - [cut]                         # ちぎる (listed cut); 小さく: a size
  - n: 2
    tasks:
      - [peel, "F:梨"]
      - [cut]                         # 8等分のくし形に切る: a shape and a count of pieces, not S
      - [trim]                        # 芯を取ります
  - n: 3
    tasks:
      - [add, "E:鍋", "A:水", "A:氷砂糖", "F:レモン汁", "F:白きくらげ|白きくらげ（乾燥）", "F:なつめ|なつめ（乾燥）"]   # ? A: the members of the inline-prefixed group; rock sugar is A
      - [heat, "C:medium"]
  - n: 4
    tasks:
      - [boil]                        # 煮立ったら
      - [heat, "C:low"]
      - [cover]
      - [simmer, "S:20分"]
  - n: 5
    tasks:
      - [add, "F:梨"]
      - [simmer, "S:10分"]            # さらに: not S
      - [add, "F:クコの実"]           # 加えたら: a temporal clause of an operation is a task (rule 3)
      - [heat_off]
  - n: 6
    tasks:
      - [rest]                        # 冷まして; そのまま: not a code
      - [transfer, "U:保存容器"]      # 移す
      - [rest, "E:冷蔵庫"]            # 冷やす
  - n: 7
    excluded: comment                 # storage, food-therapy and serving notes (3 sentences)
