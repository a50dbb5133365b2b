# Gold for k05-buta-daikon.txt (webstyle5, writer k: video-recipe / curation site; written and annotated blind from
# the spec; CC0-1.0). No blank lines between steps: each line is a step (NOTES 2).
id: k05-buta-daikon
recipe: k05-buta-daikon.txt
steps:
  - n: 1
    tasks:
      - [peel, "F:大根"]
      - [cut]
      - [cut, "F:豚バラ肉|豚バラ薄切り肉"]
      - [cut, "F:しょうが"]
  - n: 2
    tasks:
      - [heat, "E:フライパン", "A:サラダ油", "C:medium"]
      - [stir_fry, "F:豚バラ肉|豚バラ薄切り肉"]
  - n: 3
    tasks:
      # colour-change clause: state; its food is not coded (rule 2b)
      - [add, "F:大根", "F:しょうが"]
      - [stir_fry]                 # 炒め合わせる; the turns-translucent clause is a state clause
  - n: 4
    tasks:
      - [add, "A:水", "A:しょうゆ", "A:みりん", "A:酒", "A:砂糖"]   # group （A）
      - [boil]                     # 煮立たせる
      - [skim]
  - n: 5
    tasks:
      - [cover, "U:アルミホイル"]  # a sheet that covers is U (section 1); the drop-lid verb is cover
      - [simmer, "C:medium", "S:20分"]   # 弱めの中火 is medium; ほど dropped from the duration
  - n: 6
    tasks:
      - [cover]                    # lid off
      - [heat, "C:medium"]
      - [simmer, "S:5分"]          # 煮詰める; the thickened-liquid clause is a state clause, its 煮汁 not coded
  - n: 7
    tasks:
      - [heat_off]
      - [rest, "S:10分"]           # 置く with a duration (rule 11); そのまま no code
      - [rest]                     # ? なじませる is rest (section 3): a second instruction in the chain, not a temporal restatement (rule 2)
  - n: 8
    tasks:
      - [transfer, "U:器"]
      - [sprinkle, "F:小ねぎ"]     # optional clause kept (rule 8)
    dropped: [comment]             # ポイント remark after the last 。 is its own sentence (NOTES 2)
