# Gold for l01-shogayaki.txt (webstyle9, writer l: a live cooking-class stream, transcribed; written and annotated
# blind from the spec; CC0-1.0). Spoken wording: fillers (はい, じゃあ, えーと, ね), a correction inside a sentence
# (中火で…あ、ちょっと強めの中火で), a viewer's question read out. The group is 【A】, so that the mixture たれ is
# not a group name (webstyle8 NOTES 3).
id: l01-shogayaki
recipe: l01-shogayaki.txt
steps:
  - n: 1
    tasks:
      - [grate, "F:しょうが"]
      - [mix, "U:ボウル", "A:しょうゆ", "A:みりん", "A:酒", "A:砂糖"]   # A: the group 【A】; たれを作る: 作る has no row; 〜ておく
    dropped: [not-procedure]          # はい、じゃあ始めていきますね。
  - n: 2
    tasks:
      - [cut, "F:玉ねぎ"]             # 薄切り; えーと: a filler; 5mmくらい: a size
      - [cut, "F:キャベツ"]           # 千切り
      - [transfer, "U:お皿|皿"]       # 敷く (things); 〜ておきましょう: an instruction before the fact, kept
  - n: 3
    tasks:
      - [sprinkle, "F:お肉|豚ロース薄切り肉", "F:薄力粉"]   # まぶす; お肉には: a food as destination (rule 5); 薄く: not S
    dropped: [comment]                # a reason
  - n: 4
    tasks:
      - [add, "E:フライパン", "A:油|サラダ油"]   # 油をひく
      - [transfer, "F:お肉|豚ロース薄切り肉"]    # 広げる
      - [add]                         # 入れる
      - [bake, "C:medium"]            # ? corrected 中火 → 強めの中火: one heat code (強めの中火 as medium, webstyle8 NOTES 17)
  - n: 5
    tasks:
      - [flip]                        # 焼き色がついたら: a state after the bake (rule 2a)
      - [add, "F:玉ねぎ"]             # 入れちゃう
    dropped: [comment]                # はい、いい音ですねー。
  - n: 6
    tasks:
      # 玉ねぎがしんなりしたら: a state
      - [pour, "F:たれ"]              # 回し入れる; the recipe's own たれ is F
      - [mix]                         # 絡めながら; 全体に: no code
      - [simmer]                      # 煮詰める
    dropped: [comment]                # the viewer's question (its ？ inside 「」, rule 1) and the answer
  - n: 7
    tasks:
      - [transfer, "U:お皿|皿"]       # ? キャベツのお皿: the plate named by what is on it, the U word only (as e05)
      - [pour, "E:フライパン", "F:たれ"]   # フライパンに残った: 残る has no row, its E word attaches to pour (rule 5)
    dropped: [not-procedure]          # はい、完成です！
