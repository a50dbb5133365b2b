# Gold for o03-gyudon.txt (webstyle13, writer o: a Japanese blogger living abroad; written and annotated blind from
# the spec; CC0-1.0). Recipe data, steps `1.`, group mark ◎.
id: o03-gyudon
recipe: o03-gyudon.txt
steps:
  - n: 1
    tasks:
      - [peel, "F:玉ねぎ|玉ねぎ（yellow onion）"]   # 皮を剥く
      - [cut]                         # 半分に切り
      - [cut]                         # 1cm幅に切る
    dropped: [comment]
  - n: 2
    dropped: [conditional, comment]   # 大きければ…切る: a judgement (section 2)
  - n: 3
    tasks:
      - [add, "E:鍋", "A:水", "A:ほんだし", "A:醤油", "A:みりん", "A:砂糖", "A:酒"]   # ◎ stands for its members (section 2)
      - [heat, "C:medium"]            # 中火にかける
  - n: 4
    tasks:
      - [boil]                        # 煮立ったら (rule 3)
      - [add, "F:玉ねぎ"]
      - [simmer, "S:5分"]
  - n: 5
    tasks:
      - [mix, "F:牛肉|牛薄切り肉"]    # ? ほぐしながら (rule 2): 牛肉 coded on the ながら clause it stands in, not again on the main verb (NOTES 15); しんなりしたら: a state
      - [add]                         # ? 加える
      - [transfer, "T:菜箸"]          # ? 広げる as written (webstyle12 NOTES 13)
  - n: 6
    tasks:
      - [skim, "T:お玉"]              # ? すくい取る of foam (webstyle12 NOTES 12); アクが出たら: a state
  - n: 7
    tasks:
      - [heat, "C:medium"]            # 弱めの中火にする
      - [simmer, "S:10分"]
      - [flip]                        # ? 上下を返す; 途中で: not S
  - n: 8
    tasks:
      - [transfer, "U:丼", "F:ご飯"]  # 盛る
      - [transfer, "F:@7"]            # ? のせる; 汁ごと: 「ごと」 names what comes with it, not coded (NOTES 16)
  - n: 9
    tasks:
      - [transfer, "F:紅しょうが"]
    dropped: [comment]
