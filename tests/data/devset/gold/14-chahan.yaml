id: 14-chahan
recipe: 14-chahan.txt
steps:
  - n: 1
    tasks:
      # elided verb after みじん切り: one task per food (rule 4)
      - [cut, "F:ねぎ|長ねぎ"]
      - [cut, "F:焼豚"]
  - n: 2
    tasks:
      - [mix, "F:卵", "U:ボウル"]                 # 溶く
    dropped: [comment]                           # ご飯は温かいものを使うのがコツ。
  - n: 3
    tasks:
      - [heat, "E:フライパン", "C:high", "S:よく"]
      - [add, "A:サラダ油"]
  - n: 4
    tasks:
      - [pour, "F:卵", "S:一気に"]
      - [add, "F:ご飯"]                          # すぐに is a sequence word
      - [stir_fry, "T:ヘラ", "S:手早く"]          # 手早く: adverb of manner
  - n: 5
    tasks:
      - [add, "F:ねぎ|長ねぎ", "F:焼豚"]           # パラパラになったら is a state clause
      - [stir_fry]
  - n: 6
    tasks:
      - [season, "A:鶏ガラスープの素", "A:塩こしょう"]
      - [pour, "A:醤油"]                          # 最後に is a sequence word
      - [mix, "S:さっと"]
  - n: 7
    tasks:
      - [transfer, "U:皿"]
