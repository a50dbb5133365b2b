# Gold for s04-onepan-napolitan.txt (webstyle10, writer s: a one-pan single-portion post; written and annotated
# blind from the spec; CC0-1.0).
id: s04-onepan-napolitan
recipe: s04-onepan-napolitan.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:ウインナー"]         # 斜め切り, the verb elided (rule 4)
      - [cut, "F:玉ねぎ"]
      - [trim, "F:ピーマン"]          # 種を取る
      - [cut]                         # 輪切り (the verb elided)
  - n: 2
    tasks:
      - [add, "E:フライパン", "A:水", "A:コンソメ"]
      - [boil]                        # 沸騰させる
  - n: 3
    tasks:
      - [add, "F:スパゲッティ|スパゲッティ（1.6mm・ゆで時間7分）"]   # 折る has no row
      - [mix, "S:1分"]                # ? ほぐす (separating noodles): the listed mix row; 最初の1分は: a duration
  - n: 4
    tasks:
      - [add, "F:ウインナー", "F:玉ねぎ"]
      - [cover]
      - [simmer, "C:medium", "S:7分"]
      - [mix, "S:1回"]                # 途中で: not S
  - n: 5
    tasks:
      - [cover]                       # ふたを取る (listed cover)
      - [add, "F:ピーマン", "A:ケチャップ"]   # 〜くらいで: a state
  - n: 6
    tasks:
      - [heat, "C:high"]              # 強火にする
      - [stir_fry]                    # 水分を飛ばす: 飛ばす is boil only for alcohol (webstyle9 NOTES 12)
    dropped: [comment]                # ? 焼きつける感じ: a description, not an instruction
  - n: 7
    tasks:
      - [heat_off]
      - [add, "A:バター"]
      - [mix]                         # 絡める
  - n: 8
    tasks:
      - [transfer, "U:お皿|皿"]
      - [sprinkle, "F:粉チーズ"]      # ふる; cheese typed F
    dropped: [comment]                # ? 〜のまま食べれば: a remark on eating from the pan
