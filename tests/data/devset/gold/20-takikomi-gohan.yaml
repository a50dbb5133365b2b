id: 20-takikomi-gohan
recipe: 20-takikomi-gohan.txt
steps:
  - n: 1
    tasks:
      - [wash, "F:米"]                          # 研ぐ
      # ザルにあげる is not in the table: no task; its U word attaches to the next task (rule 2b/5)
      - [rest, "U:ザル", "S:30分"]               # 置く with a duration
  - n: 2
    tasks:
      # parallel construction, verb elided after ささがき: one task per food (rule 4)
      - [cut, "F:鶏肉|鶏もも肉"]
      - [cut, "F:ごぼう"]
      - [cut, "F:にんじん"]
      - [cut, "F:油揚げ"]
  - n: 3
    tasks:
      - [add, "E:炊飯器", "F:@1|米"]
      - [add, "A:醤油", "A:みりん", "A:酒", "A:顆粒だし"]
      - [pour, "A:水"]                          # 2合の目盛りまで is a quantity
  - n: 4
    tasks:
      - [transfer, "F:@2|具材", "F:米"]           # 米の上に: a food as destination (rule 5)
    dropped: [comment]                          # 混ぜないでください！ (a prohibition, no action)
  - n: 5
    tasks:
      - [simmer]                                # 炊く; 普通モード is not a code
  - n: 6
    tasks:
      - [rest, "S:10分"]                         # 蒸らす; 炊飯が終わったら is a state clause
      - [mix, "T:しゃもじ", "S:さっくり"]
