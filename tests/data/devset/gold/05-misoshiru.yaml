id: 05-misoshiru
recipe: 05-misoshiru.txt
steps:
  - n: 1
    tasks:
      - [marinate, "F:わかめ|乾燥わかめ", "A:水", "S:5分"]   # 浸す
      - [drain]
  - n: 2
    tasks:
      - [cut, "F:豆腐|絹ごし豆腐"]
      - [cut, "F:長ねぎ"]
  - n: 3
    tasks:
      - [add, "E:鍋", "A:水", "A:顆粒だし"]    # 600ml is a quantity, not a code
      - [heat]                               # 火にかける
  - n: 4
    tasks:
      - [boil]                               # 沸騰したら (rule 3)
      - [add, "F:豆腐", "F:@1|わかめ"]
      - [simmer, "C:low", "S:2分"]
  - n: 5
    tasks:
      - [heat_off]
      - [mix, "A:味噌"]                      # 溶き入れる takes its first verb 溶く (rule 4)
    # the ※ line has no number, so it belongs to step 5; it is a warning, not an instruction
    dropped: [comment]
  - n: 6
    tasks:
      - [transfer, "U:器"]
      - [sprinkle, "F:ねぎ|長ねぎ"]
