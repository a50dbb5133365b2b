# Gold for o05-kokuto-mushipan.html (webstyle11, writer o: an OCR transcription of a Showa cookbook on an archive
# page; written and annotated blind from the spec; CC0-1.0). HTML with JSON-LD, a list of plain strings; step
# references in kanji numerals (「一の黒砂糖水」「二のボール」); 〓 for an unreadable character; the body not annotated.
id: o05-kokuto-mushipan
recipe: o05-kokuto-mushipan.html
steps:
  - n: 1
    tasks:
      - [crush, "A:黒砂糖", "S:細かく"]   # 砕く; 細かく as S on a crush (puripuri-1 1)
      - [add, "E:小鍋|鍋", "A:水"]    # 水の半量と共に: a quantity of water
      - [heat]                        # 火にかける
      - [dissolve]                    # 溶かす
      - [rest]                        # 冷まして置く: 置く an auxiliary
  - n: 2
    tasks:
      - [mix, "F:メリケン粉|小麦粉", "F:重曹"]   # 合はせる; ? 重曹 typed F like ベーキングパウダー (webstyle10)
      - [add, "U:ボール|ボウル", "S:二度|2度"]   # ? 篩ふ (sift) has no row: its count attaches to the next task (rule 5)
  - n: 3
    tasks:
      - [mix, "F:卵", "S:よく"]       # 溶く
      - [add, "F:@1|黒砂糖水", "A:水", "A:酢"]   # ? 一の黒砂糖水: a step reference in a kanji numeral (rule 10)
      - [mix]                         # 混ぜ合はす
  - n: 4
    tasks:
      - [pour, "U:ボール|ボウル", "F:@2"]   # ? 二のボール: the container plus F:@2 (rule 10); これ not coded
      - [mix, "S:さつくりと|さっくり", "S:手早く"]
    dropped: [comment]                # negated (練つてはならぬ)
  - n: 5
    tasks:
      - [transfer, "E:蒸器|蒸し器", "U:濡れ布巾|布巾"]   # 敷く; ? 蒸器 typed E; the cloth laid under typed U (webstyle10)
      - [pour, "U:型", "F:生地"]      # 型に流した生地: a relative clause (rule 12); 湯気の立つたところへ: a state
      - [transfer, "F:生地"]          # 並べる
      - [steam, "C:high", "S:二十分|20分"]
  - n: 6
    excluded: no-cooking              # a skewer check
  - n: 7
    tasks:
      - [transfer, "U:型"]            # 型から取り出す; 熱いうちに: no code
      - [cover, "U:布巾"]             # ? 布巾をかける read as covering (like ラップをかける); 〓 gives nothing
      - [rest]                        # 冷ます
  - n: 8
    excluded: comment                 # ? a page number
