# Gold for g02-kenchinjiru.txt (webstyle9, writer g: a local government's 郷土料理 page; written and annotated blind
# from the spec; CC0-1.0). One step a line, no numbers: lines opening with 「・」 and heading lines 【下ごしらえ】 【作り方】,
# all numbered from 1 (recipe-format.md); the headings are not-procedure (rule 9).
id: g02-kenchinjiru
recipe: g02-kenchinjiru.txt
steps:
  - n: 1
    excluded: not-procedure           # 【下ごしらえ】
  - n: 2
    tasks:
      - [cut, "F:大根", "F:にんじん"] # いちょう切り; two foods, one verb: one task
  - n: 3
    tasks:
      - [cut, "F:ごぼう"]             # ? ささがきにする read as a cut style (as puripuri-3)
      - [marinate, "A:水"]            # さらす
  - n: 4
    tasks:
      - [peel, "F:里いも"]
      - [cut]                         # 輪切り
      - [knead, "A:塩"]               # 塩もみする (as q05)
      - [wash]
  - n: 5
    tasks:
      - [cut, "F:こんにゃく"]         # 短冊に
      - [parboil, "S:さっと"]
  - n: 6
    tasks:
      - [wrap, "F:豆腐|木綿豆腐", "T:ペーパータオル"]   # 包む; a paper wrapping to blot typed T (webstyle8 NOTES 15)
      - [rest, "S:15分"]              # おく with a duration
      - [drain]                       # 水切りをする (webstyle8 NOTES 12)
  - n: 7
    tasks:
      - [cut, "F:ねぎ|長ねぎ"]        # 小口切り; 1cm幅: a size
  - n: 8
    excluded: not-procedure           # 【作り方】
  - n: 9
    tasks:
      - [heat, "E:鍋", "A:ごま油"]    # 油を熱する
      - [crush, "F:豆腐|木綿豆腐"]    # ? くずす (crumbling by hand) read as 潰す (rule 15); 手で: no code
      - [add]                         # 入れる
      - [stir_fry]
  - n: 10
    tasks:
      # 豆腐の水分がとんだら: a state (飛ぶ, intransitive, is not the boil sense)
      - [add, "F:野菜", "F:こんにゃく"]   # ? ねぎ以外の野菜: ねぎ named as excluded, not coded
      - [stir_fry]                    # 全体に油がまわるまで: a state
  - n: 11
    tasks:
      - [pour, "A:だし汁"]
      - [boil]                        # 煮立ったら
      - [skim]
      - [simmer, "C:low", "S:15分"]   # 野菜がやわらかくなるまで: a state; ほど dropped
  - n: 12
    tasks:
      - [season, "A:酒", "A:しょうゆ", "A:塩"]
      - [add, "F:ねぎ|長ねぎ"]
      - [boil]                        # ? ひと煮立ちさせる read as 煮立たせる
  - n: 13
    excluded: comment                 # 【メモ】 (a label opening the sentence) and a history note
  - n: 14
    excluded: conditional             # 圧力鍋を使う場合は…
