# Gold for n04-voice-tonjiru.json (webstyle13, writer n: email newsletters and voice-assistant readouts; written and
# annotated blind from the spec; CC0-1.0). JSON-LD with a `speakable` SpeakableSpecification (not annotated);
# HowToSteps `position`/`text`, each text opened by 「ステップN。」 (not-procedure, NOTES 6).
id: n04-voice-tonjiru
recipe: n04-voice-tonjiru.json
steps:
  - n: 1
    tasks:
      - [peel, "F:大根", "F:にんじん"]   # ? one clause, two foods
      - [cut]                         # いちょう切り
      - [cut, "F:ごぼう"]             # ささがき
      - [marinate, "A:水"]            # さらす
    dropped: [not-procedure]
  - n: 2
    tasks:
      - [cut, "F:こんにゃく", "T:スプーン"]   # ちぎる
      - [parboil]                     # 下ゆでする
      - [cut, "F:豚肉|豚バラ薄切り肉"]
    dropped: [not-procedure]
  - n: 3
    tasks:
      - [add, "E:鍋", "A:ごま油"]
      - [heat, "C:medium"]
      - [stir_fry, "F:豚肉|豚バラ薄切り肉"]
      - [drain, "F:ごぼう"]           # 水気を切ったごぼう (rule 12)
      - [add, "F:ごぼう", "F:大根", "F:にんじん", "F:こんにゃく"]   # 肉の色が変わったら: a state
      - [stir_fry, "S:2分"]
    dropped: [not-procedure]
  - n: 4
    tasks:
      - [pour, "A:だし汁"]
      - [heat, "C:high"]              # 強火にする
      - [boil]                        # 沸騰したら (rule 3)
      - [skim]
      - [heat, "C:low"]
      - [simmer, "S:10分"]
    dropped: [not-procedure, no-cooking]   # ? the timer question (NOTES 7)
  - n: 5
    tasks:
      - [heat_off]                    # 野菜が柔らかくなったら: a state
      - [mix, "A:味噌"]               # ? 溶き入れる: a compound read by its first verb 溶く (mix, rule 4), not dissolve (NOTES 9)
    dropped: [not-procedure]
  - n: 6
    tasks:
      - [cut, "F:長ねぎ"]
      - [add]
      - [heat]                        # 火にかける; 再び: not S
      - [heat_off]                    # 沸騰直前で: a noun phrase, no boil task
    dropped: [not-procedure]
  - n: 7
    tasks:
      - [transfer, "U:お椀|椀"]       # 盛り付ける
    dropped: [not-procedure, conditional, not-procedure]   # ステップ7。; お好みで…ふってください (rule 8); 完成です
  - n: 8
    excluded: no-cooking              # ? a voice command to the device (NOTES 7)
