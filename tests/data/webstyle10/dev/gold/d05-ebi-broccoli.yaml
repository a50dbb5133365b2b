# Gold for d05-ebi-broccoli.txt (webstyle10, writer d: a weight-loss blog; written and annotated blind from the
# spec; CC0-1.0).
id: d05-ebi-broccoli
recipe: d05-ebi-broccoli.txt
steps:
  - n: 1
    tasks:
      - [marinate, "F:えび|むきえび", "A:塩水", "S:10分"]   # ? つける (soak) as 漬ける; 解凍する has no row
      - [trim]                        # ? 背ワタがあれば取る: an optional clause in a sentence with another action, kept (rule 8)
  - n: 2
    tasks:
      - [wipe, "T:キッチンペーパー", "S:しっかり"]   # 水気を拭き取る (rule 6)
      - [knead, "A:酒", "F:片栗粉"]   # もみ込む
    dropped: [comment]                # 〜ておくと…なります (a hypothetical)
  - n: 3
    tasks:
      - [add, "F:ブロッコリー", "U:耐熱容器"]
      - [cover, "U:ラップ"]
      - [microwave, "E:レンジ|電子レンジ", "S:2分"]   # レンジでチンする
  - n: 4
    tasks:
      - [cut, "F:にんにく"]
    dropped: [conditional]            # ? 〜でもいいけど…最後に入れてね: an alternative and its advice
  - n: 5
    tasks:
      - [add, "E:フライパン", "A:オリーブオイル", "F:にんにく"]   # ? fresh garlic typed F (an ingredient, not a dried spice)
      - [heat, "C:low", "S:じっくり"]  # ? 弱火にかけ、…じっくり加熱する: the second restates the heating just instructed (rule 2a), one task with the codes of both (NOTES); 香りが立つまで: a state
  - n: 6
    tasks:
      - [heat, "C:medium"]            # 中火にする
      - [transfer, "F:えび|むきえび"] # 並べる
      - [bake, "S:1分"]               # 両面を…ずつ: no code
  - n: 7
    tasks:
      - [add, "F:ブロッコリー"]
      - [stir_fry]                    # 炒め合わせる
      - [season, "A:塩", "A:黒こしょう"]
  - n: 8
    tasks:
      - [pour, "F:卵白"]              # 回し入れる
      - [mix, "S:大きく"]
      - [heat_off]                    # 半熟で: a state
  - n: 9
    excluded: comment                 # 【ポイント】 a label; a hypothetical 〜と and a storage remark
  - n: 10
    excluded: comment                 # ? a nutrition line
  - n: 11
    excluded: reference               # a pointer to another recipe by its ID (rule 16)
