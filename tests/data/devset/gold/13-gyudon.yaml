id: 13-gyudon
recipe: 13-gyudon.txt
# Steps have no final 。 (line ends are sentence ends).
steps:
  - n: 1
    tasks:
      - [cut, "F:玉ねぎ"]
  - n: 2
    tasks:
      - [add, "E:フライパン", "A:水", "A:醤油", "A:みりん", "A:砂糖", "A:酒", "A:顆粒だし"]
      - [heat, "C:medium"]
  - n: 3
    tasks:
      - [boil]                                  # 煮立ったら (rule 3)
      - [add, "F:玉ねぎ"]
      - [simmer, "S:5分"]                       # くたっとするまで is a state clause
  - n: 4
    tasks:
      # 広げる is transfer in the table; followed as written (1枚ずつ is a quantity)
      - [transfer, "F:牛肉|牛こま切れ肉"]
      - [add]
      - [mix]                                   # ほぐしながら
      - [simmer]
      - [skim, "S:丁寧に"]
  - n: 5
    tasks:
      # おろし生姜 is a noun (grated ginger, F): no grate task
      - [add, "F:おろし生姜"]
      - [simmer, "C:low", "S:10分"]
      - [heat_off]
  - n: 6
    tasks:
      # よそう means 盛る (spec 3a rule 15, added after this gold was first written): transfer with its destination
      - [transfer, "U:どんぶり|丼", "F:ご飯"]
      - [transfer, "F:@4"]      # たっぷり is a quantity
  - n: 7
    # names only an ingredient (would be a complemented add), but optional: conditional (rule 8)
    excluded: conditional
