# Gold for l06-macaroni-gratin.txt (webstyle9, writer l: a live cooking-class stream, transcribed; written and
# annotated blind from the spec; CC0-1.0). An oven dish; a correction of how to add the milk (step 6).
id: l06-macaroni-gratin
recipe: l06-macaroni-gratin.txt
steps:
  - n: 1
    tasks:
      - [heat, "E:オーブン", "C:preheat", "S:220℃"]   # 予熱する; ? 予熱 is both the operation and the C word (section 3, 3's table)
  - n: 2
    tasks:
      - [cut, "F:玉ねぎ"]             # 薄切り, the verb elided
      - [cut, "F:マッシュルーム"]     # 〜も薄切りです
    dropped: [conditional]            # 背ワタがあれば取って: an action that hangs on what is seen (rule 8)
  - n: 3
    tasks:
      - [add, "A:塩", "A:お湯|湯"]    # 塩を入れたお湯: a relative clause (rule 12)
      - [parboil, "F:マカロニ", "A:お湯|湯"]   # 袋の表示より1分短く: ? not S (a time relative to the packet, not a duration)
      - [drain, "U:ザル"]             # ザルにあげる
  - n: 4
    tasks:
      - [dissolve, "E:フライパン", "A:バター"]   # 溶かす
      - [stir_fry, "F:玉ねぎ", "C:medium"]       # 弱めの中火 is medium; しんなりするまで: a state
      - [add, "F:えび|むきえび", "F:マッシュルーム"]
      - [stir_fry]                    # えびの色が変わるまで: a state
  - n: 5
    tasks:
      - [sprinkle, "F:薄力粉"]        # ふり入れる (rule 4)
      - [stir_fry, "S:1分"]           # くらい dropped; 粉っぽさがなくなるまで: a state
  - n: 6
    tasks:
      - [add, "F:牛乳", "S:2回"]      # ? the corrected wording (最初に半分, あとは2回に分けて): one add; 3回 of the retracted words not coded
      - [mix, "S:よく"]               # そのたびに: no code
      - [simmer]                      # とろみがつくまで: a state
  - n: 7
    tasks:
      - [season, "A:コンソメ|コンソメ（顆粒）", "A:塩", "A:こしょう"]
      - [add, "F:マカロニ"]
      - [mix]
      - [heat_off]
  - n: 8
    tasks:
      - [pour, "U:耐熱皿"]            # 流し入れる
      - [sprinkle, "F:チーズ|ピザ用チーズ", "F:パン粉"]   # 散らす
  - n: 9
    tasks:
      - [bake, "E:オーブン", "S:12分"]   # 焼き色がつくまで: a state; できあがり in the same sentence
      - [transfer, "U:トレー"]        # ? のせる onto a wooden tray for serving, kept; トレー typed U (as バット); 器ごと: 器 not coded; 出す has no row
