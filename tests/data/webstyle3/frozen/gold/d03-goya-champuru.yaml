# Gold for d03-goya-champuru.txt (batch B, written and annotated blind from the spec by helper H8; CC0-1.0).
id: d03-goya-champuru
recipe: d03-goya-champuru.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:ゴーヤー"]
      - [trim, "T:スプーン"]   # seeds and pith are what is removed, not foods
      - [cut]
      - [sprinkle, "A:塩"]
      - [knead]
      - [rest, "S:10分"]       # temporal clause of a leave-for-a-time verb (rules 3, 11)
      - [wash, "S:さっと"]
      - [drain]
    dropped: [not-procedure]
  - n: 2
    tasks:
      - [wrap, "F:豆腐|木綿豆腐", "T:ペーパータオル"]  # paper towel used to blot: T
      - [transfer, "U:耐熱皿"]
      - [microwave, "E:電子レンジ", "S:2分"]         # 600W is power, not S
      - [rest]
      - [cut]                                         # tear into pieces
    dropped: [not-procedure]
  - n: 3
    tasks:
      - [heat, "E:フライパン", "A:サラダ油", "C:high"]
      - [transfer, "F:豆腐|木綿豆腐"]
      - [bake, "S:こんがりと"]
      - [transfer]
    dropped: [not-procedure]
  - n: 4
    tasks:
      - [add, "E:フライパン", "A:サラダ油"]
      - [add, "F:豚肉|豚こま切れ肉"]
      - [stir_fry]
      - [add, "F:ゴーヤー"]
      - [stir_fry, "S:2分"]    # temporal clause with an operation verb (rule 3)
      - [add, "F:豆腐|木綿豆腐"]
      - [pour, "A:しょうゆ"]
      - [mix, "F:卵"]          # relative clause (rule 12)
      - [pour, "F:卵"]
      - [mix, "S:ざっと"]
      # half-set clause: state
      - [heat_off]
      - [transfer, "U:器"]
      - [transfer, "F:かつお節"]
    dropped: [not-procedure]
