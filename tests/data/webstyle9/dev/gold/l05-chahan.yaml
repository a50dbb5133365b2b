# Gold for l05-chahan.json (webstyle9, writer l: a live cooking-class stream, transcribed; written and annotated
# blind from the spec; CC0-1.0). JSON-LD, HowToSteps with `position` and `text` (position not annotated).
id: l05-chahan
recipe: l05-chahan.json
steps:
  - n: 1
    tasks:
      - [cut, "F:ねぎ|長ねぎ", "F:焼豚"]   # 刻む; two foods, one verb: one task (as webstyle8 t04); 5mm角くらい: a size
    dropped: [comment]                # a reason (〜ので)
  - n: 2
    tasks:
      - [crack, "U:お茶碗|茶碗", "F:卵"]   # ? お茶碗 typed U
      - [mix]                         # ほぐす (listed under mix)
  - n: 3
    tasks:
      - [heat, "E:フライパン", "C:high", "S:しっかり"]
      - [add, "A:油|サラダ油"]
      - [rest]                        # ? なじませる (coating the pan) as listed (webstyle8 NOTES 11b); 全体に: no code
    dropped: [comment]                # 煙がちょっと出るくらいまでね: a guide, no verb of its own
  - n: 4
    tasks:
      - [pour, "F:卵", "S:一気に"]    # 流し入れる
      - [transfer, "F:ご飯|温かいご飯"]   # のせる; すぐ: not S
      # ? お玉の背でご飯を押さえつけるように: 押さえつける has no row, its T word attaches to the next task (rule 5)
      - [mix, "T:お玉", "F:卵", "F:ご飯|温かいご飯"]   # 混ぜながら
      - [stir_fry]
  - n: 5
    tasks:
      # ご飯がパラッとしてきたら: a state
      - [add, "F:焼豚", "F:ねぎ|長ねぎ"]
      - [sprinkle, "A:塩", "A:こしょう"]   # ふる
      - [stir_fry, "S:30秒"]          # さらに: not S
  - n: 6
    tasks:
      - [pour, "A:しょうゆ"]          # 回し入れる; ? 鍋肌から: 鍋肌 is the side of the pan, not coded (not a container word); 最後に: not S
      - [stir_fry, "S:ざっと"]        # 炒め合わせる
    dropped: [comment]                # a guide (〜たらOK)
  - n: 7
    tasks:
      # ? お玉に詰める: 詰める has no row (a cup shape for the rice), no task; お玉 attaches to the next task (rule 5)
      - [flip, "T:お玉", "U:お皿|皿", "S:ぱかっと"]   # ひっくり返す; ? ぱかっと: a manner word, S (as webstyle8's パラッと, ガッと)
      - [transfer]                    # 盛る
    dropped: [comment]                # はい、お店っぽい！
