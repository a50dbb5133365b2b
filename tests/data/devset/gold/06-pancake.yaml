id: 06-pancake
recipe: 06-pancake.txt
steps:
  - n: 1
    tasks:
      - [add, "U:ボウル", "F:卵", "F:牛乳", "A:砂糖"]
      - [mix, "T:泡立て器", "S:しっかり"]
  - n: 2
    tasks:
      - [add, "U:ボウル", "F:@1", "F:HM|ホットケーキミックス"]   # （１）のボウル: the container plus @1 (rule 10)
      - [mix, "S:さっくり"]          # 粉っぽさがなくなるまで is a state clause
    dropped: [comment]               # 混ぜすぎ注意～
  - n: 3
    tasks:
      - [heat, "E:ﾌﾗｲﾊﾟﾝ|フライパン", "C:medium"]   # 弱めの中火 is medium
      - [add, "A:サラダ油"]
  - n: 4
    tasks:
      - [pour, "E:フライパン", "C:heated", "F:@2|生地", "T:お玉"]   # 熱した before a cookware noun (rule 5)
      - [bake, "C:low", "S:3分"]
  - n: 5
    tasks:
      # 穴があいてきたら is a state clause
      - [flip]
      - [bake, "S:2分"]
  - n: 6
    tasks:
      - [transfer, "U:お皿|皿"]
      - [transfer, "A:バター"]       # のせる
      # optional clause inside a sentence with other actions is kept (rule 8); the trailing ☆ is decoration (no ☆ group)
      - [pour, "A:メープルシロップ"]
