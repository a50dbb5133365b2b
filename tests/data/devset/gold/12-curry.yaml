id: 12-curry
recipe: 12-curry.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:肉|豚肩ロース肉", "F:野菜"]     # 食べやすい大きさ is a size, not S
  - n: 2
    tasks:
      - [add, "E:鍋", "A:サラダ油"]
      - [heat, "C:medium"]
      - [stir_fry, "F:肉|豚肩ロース肉"]
  - n: 3
    tasks:
      - [add, "F:玉ねぎ", "F:にんじん", "F:じゃがいも"]
      - [stir_fry]                              # しんなりするまで is a state clause
  - n: 4
    tasks:
      - [add, "A:水"]
      - [heat, "C:high"]                        # 強火にする
      - [boil]
      - [skim]
  - n: 5
    tasks:
      - [heat, "C:low"]
      - [cover]
      - [simmer, "S:15分"]
  - n: 6
    tasks:
      - [heat_off]
      # rule 4 says 割り入れる is crack; followed as written even for roux
      - [crack, "A:ルー|カレールー"]
      - [mix, "S:よく"]
      - [dissolve]
  - n: 7
    tasks:
      - [heat, "C:low"]                         # 弱火にかける
      - [mix, "S:時々"]
      - [simmer, "S:10分"]
  - n: 8
    tasks:
      - [transfer, "F:ご飯", "U:器"]
    # 〜を添えても◎ is a suggestion (comment); the ◎ is not a group mark here (no ◎ group)
    dropped: [comment]
