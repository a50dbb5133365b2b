# Gold for c01-mestin-takikomi.txt (webstyle8, writer c: an outdoor/camp cook's blog; written and annotated blind
# from the spec; CC0-1.0). Steps are blocks numbered 「1.」, each line ends a sentence; メスティン typed E (a pot).
id: c01-mestin-takikomi
recipe: c01-mestin-takikomi.txt
steps:
  - n: 1
    tasks:
      - [wash, "F:米"]                # 研ぐ
      - [drain]                       # 水気を切る; what is removed is not coded (rule 6)
      - [add, "E:メスティン"]         # the topic 米 is coded once, on the chain's first task (webstyle7 NOTES 14)
      - [pour, "A:水"]
      - [marinate, "S:30分"]          # ? 浸水させる read as 浸す (rule 15); ほど dropped
  - n: 2
    tasks:
      - [cut, "F:鶏もも肉|鶏肉"]      # parallel construction with an elided verb (rule 4): one task per food
      - [cut, "F:ごぼう"]             # ささがき as a cut style
      - [cut, "F:にんじん"]
    dropped: [comment]                # さらさなくてOK: negated, with a reason
  - n: 3
    tasks:
      - [add, "E:メスティン", "F:@1", "A:しょうゆ", "A:酒", "A:顆粒だし|だし", "A:ごま油"]   # container with a reference (rule 10); group A
      - [mix, "S:ざっと"]             # ? ざっと as ざっくり (manner)
      - [transfer, "F:@2|具"]         # ? 乗っける: colloquial 乗せる (rule 15); 上に: a place
    dropped: [comment]                # 〜のがコツ
  - n: 4
    tasks:
      # ? 火をつける (light the fuel) has no row: no task; its E word 固形燃料 attaches to the next task (rules 2b, 5)
      - [cover, "E:固形燃料", "E:メスティン"]   # ? ふたをした: a relative clause (rule 12), head noun coded here too
      - [transfer, "E:メスティン"]    # 乗せる
      - [rest]                        # ? 放置(する) as 置く for a time, verb left out (rule 15); 燃え尽きるまで: a state
  - n: 5
    tasks:
      # 火が消えたら: a state clause
      - [wrap, "U:タオル"]            # ? a cloth that wraps (insulates) typed U by use (section 1)
      - [flip]
      - [rest, "S:10分"]              # 蒸らす
  - n: 6
    tasks:
      - [cover]                       # ふたを開ける as 蓋を取る (webstyle7 NOTES 11a)
      - [mix, "S:ざっくり"]           # 底から: a place, no code
    dropped: [comment]                # おこげできてたら勝ち！
