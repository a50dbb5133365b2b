# Gold for l02-nikujaga.txt (webstyle9, writer l: a live cooking-class stream, transcribed; written and annotated
# blind from the spec; CC0-1.0). Each step line opens with a timestamp 「[mm:ss]」, not a step-number form of
# recipe-format.md: steps numbered from 1, the timestamp gives no code.
id: l02-nikujaga
recipe: l02-nikujaga.txt
steps:
  - n: 1
    tasks:
      - [peel, "F:じゃがいも"]
      - [cut]                         # 4つ…いや、大きいのは6つに: a corrected size, one cut
      - [marinate, "A:水"]            # さらす; 〜ておいてくださいね
  - n: 2
    tasks:
      - [cut, "F:玉ねぎ"]             # くし形, the verb elided (rule 4)
      - [cut, "F:にんじん"]           # 乱切りで
      - [parboil, "F:しらたき", "S:さっと"]   # 下ゆでする
      - [cut]                         # 食べやすい長さ: a size
  - n: 3
    tasks:
      - [add, "E:鍋", "A:油|サラダ油"]
      - [heat, "C:medium"]            # 中火にかける
      - [stir_fry, "F:お肉|牛こま切れ肉"]   # お肉から
      # お肉の色が…変わったら: a state; 半分くらい: not coded
      - [add, "F:野菜", "F:しらたき"] # 野菜: a collective word as written
      - [stir_fry]                    # 油がまわるまで: a state
  - n: 4
    tasks:
      - [add, "A:だし汁"]
      - [boil]                        # 煮立ったら
      - [skim]
    dropped: [comment]                # 全部取らなくても大丈夫: a reassurance, negated
  - n: 5
    tasks:
      - [add, "A:砂糖"]               # ? 砂糖から入れます、砂糖からね、しょうゆはまだです: one sentence, one add (しょうゆ named as not yet)
      - [cover]                       # 落としぶたをする (webstyle8 NOTES 11a)
      - [simmer, "C:low", "S:5分"]
  - n: 6
    tasks:
      - [add, "A:しょうゆ", "A:みりん"]
      - [cover]                       # また: not S
      - [simmer, "S:10分"]            # くらい dropped (as ほど); また: not S
    dropped: [comment]                # はい5分たちました。
  - n: 7
    tasks:
      # 竹ぐしがすっと通ったら: a state (a skewer check inside a temporal clause, no task)
      - [heat_off]
      - [rest]                        # 冷ます; そのまま: no code
    dropped: [comment]                # a reason (冷めるときに: a state in an explanation)
  - n: 8
    tasks:
      - [heat]                        # 温め直す (rule 15)
      - [transfer, "U:器"]
    dropped: [comment]                # a viewer's chat line and the answer
