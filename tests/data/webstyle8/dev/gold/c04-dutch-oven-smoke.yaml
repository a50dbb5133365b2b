# Gold for c04-dutch-oven-smoke.txt (webstyle8, writer c: an outdoor/camp cook's blog; written and annotated blind
# from the spec; CC0-1.0). One step a line numbered 「①」; ダッチオーブン typed E; smoking (燻す has no row).
id: c04-dutch-oven-smoke
recipe: c04-dutch-oven-smoke.txt
steps:
  - n: 1
    tasks:
      - [peel, "F:ゆで卵"]            # 殻をむく
      - [wipe, "T:キッチンペーパー", "S:しっかり"]   # 水分: removed, not coded; 表面: a part
      - [wipe, "F:チーズ|プロセスチーズ"]   # 同じく: not S
    dropped: [comment]                # a warning with a reason
  - n: 2
    tasks:
      - [transfer, "E:ダッチオーブン", "U:アルミホイル"]   # 敷く; a sheet that lines is U; 底に: a part
      - [transfer, "F:スモークチップ|スモークチップ（サクラ）", "A:ザラメ"]   # ? smoking chips typed F (listed among the ingredients); ザラメ a sugar, A
  - n: 3
    tasks:
      - [transfer, "U:網"]            # ? セットする as 置く (a thing somewhere, rule 15); 網 a rack, U
      - [transfer, "F:卵|ゆで卵", "F:チーズ|プロセスチーズ", "F:ウインナー"]   # 並べる; 間隔あけて: no code
  - n: 4
    tasks:
      - [cover]
      - [heat, "C:medium"]            # 中火にかける
      # 煙が出てきたら: a state clause
      - [heat, "C:low"]               # 弱火にする
      # ? 燻す has no row and no exact synonym: no task; its 10分 has no later task in the step, not coded
  - n: 5
    tasks:
      - [heat_off]
      # ふたしたまま: a state kept, no task (webstyle7 NOTES 10)
      - [rest, "S:10分"]              # ? 放置, verb left out, as 置く for a time (rule 15)
  - n: 6
    tasks:
      - [transfer]                    # 取り出す
      - [rest]                        # 粗熱を取る
    dropped: [comment]                # 〜と味が落ち着く: advice, hypothetical 〜と
