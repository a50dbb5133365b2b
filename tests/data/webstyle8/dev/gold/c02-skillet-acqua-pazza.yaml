# Gold for c02-skillet-acqua-pazza.txt (webstyle8, writer c: an outdoor/camp cook's blog; written and annotated blind
# from the spec; CC0-1.0). Steps are blocks numbered 「1.」; the long recipe (chatter, a campfire guide step, a
# skillet-care step); スキレット and 焚き火台 typed E (a pan, a heater).
id: c02-skillet-acqua-pazza
recipe: c02-skillet-acqua-pazza.txt
steps:
  - n: 1
    tasks:
      - [wipe, "F:鯛|真鯛|真鯛（ウロコと内臓を取ったもの）", "T:キッチンペーパー", "S:しっかり"]   # 水気: what is removed (rule 6)
      - [cut]                         # 切り込みを入れる (as 包丁を入れる); 斜めに, 2本ずつ: no code
      - [sprinkle, "A:塩", "S:まんべんなく"]   # ? まんべんなく as a manner adverb
      - [rest, "S:15分"]              # 置く with a duration (rule 11)
      - [wipe]                        # 拭き取る; 出てきた: 出る has no row; また: sequence word
      # ? 拭いた鯛: restates the wipe just instructed (rule 13; webstyle7 NOTES 9), its head coded on the main task
      - [wrap, "F:鯛|真鯛", "U:ラップ"]   # a sheet that wraps is U
      - [add, "U:クーラーボックス"]   # ? a cool box typed U (a container); 一番冷えるとこに: a place; 運ぶ has no row
    dropped: [comment, comment]       # advice (〜と…楽); a reason with a warning (サボるなよ)
  - n: 2
    tasks:
      - [wash, "F:あさり|あさり（砂抜き済み）"]   # こすり合わせる has no row
      - [trim, "F:ミニトマト"]        # ヘタを取る
      - [cut]
      - [crush, "F:にんにく", "T:包丁"]   # 包丁の腹で
    dropped: [conditional]            # ? 種ありなら…抜いとくと楽: an option (rule 8), though worded as advice
  - n: 3
    excluded: comment                 # a guide for the fire and a reason
  - n: 4
    tasks:
      - [transfer, "E:焚き火台", "E:スキレット"]   # ? 置く with only a place (rule 11); 焚き火台 a heater, E
      - [add, "A:オリーブオイル", "F:にんにく"]
      - [heat, "C:low", "S:じっくり"]
      # にんにくの香りが立ってきたら: a state clause
      - [add, "F:鯛|真鯛|真鯛（ウロコと内臓を取ったもの）"]   # 投入, verb left out
    dropped: [comment]                # ? how a campfire's 弱火 is made: an explanation, not a step performed now (寄せる not coded)
  - n: 5
    tasks:
      - [flip, "T:トング"]            # 返しながら
      - [bake, "S:こんがり"]          # 焼き色をつける; ? (片面2分くらい): a bracketed aside gives no codes (rule 1)
    dropped: [comment, conditional]   # ? 返すのは1回だけ: a constraint with a reason; くっついたら…待て: hangs on what is seen (はがさず negated)
  - n: 6
    tasks:
      - [add, "F:あさり|あさり（砂抜き済み）", "F:ミニトマト", "F:オリーブ|ブラックオリーブ", "A:白ワイン", "A:水"]
      - [cover]                       # ふたする
      - [heat, "C:high"]              # ? 「ふたして強火。」: 強火(にする) with the verb left out (webstyle7 NOTES 12)
      - [boil]                        # 沸いたら: intransitive of 沸かす (rule 14)
      - [heat, "C:medium"]            # ? 中火に落とす as 中火にする (rule 15)
      - [bake, "S:8分"]               # 蒸し焼きにする
    dropped: [comment]                # 〜と上からも火が入る: advice, hypothetical 〜と
  - n: 7
    tasks:
      # あさりの口が開いたら: a state clause
      - [cover]                       # ふたを取る
      - [pour, "F:汁", "T:スプーン", "F:鯛|真鯛"]   # 回しかけながら; 鯛に: a food as destination (rule 5)
      - [simmer, "S:2分"]             # 煮詰める
    dropped: [conditional]            # ? 口が開かないあさりは…取り除いて: an action on what is seen (webstyle7 NOTES 5)
  - n: 8
    tasks:
      - [season, "A:塩", "A:こしょう"]   # 味をととのえる
      - [cut, "F:パセリ|イタリアンパセリ"]   # ちぎる
      - [sprinkle]                    # 散らす
    dropped: [comment]                # tasting advice (rule 8), the second sentence
  - n: 9
    tasks:
      - [bake, "F:バゲット", "U:網", "S:軽く"]   # ? あぶる read as 焼く (rule 15); 網 typed U (a rack)
      - [serve]                       # 添える
    dropped: [comment, conditional]   # eating advice; 〆は…てもOK: an option
  - n: 10
    excluded: comment                 # ? caring for the skillet after the meal (as a storage note, webstyle7 NOTES 4), although it names 入れる, 火にかける, 塗る; then a warning
