id: 21-mugen-cabbage
recipe: 21-mugen-cabbage.txt
# Step numbers followed by a half-width space; no final 。
steps:
  - n: 1
    tasks:
      - [cut, "F:キャベツ"]                      # ちぎる
      - [add, "U:耐熱ボウル|ボウル"]
  - n: 2
    tasks:
      - [cover, "S:ふんわり"]                    # ラップをする; ふんわりと is an adverb of manner
      - [microwave, "E:電子レンジ", "S:3分"]     # (600W) is a bracketed aside and power: no code
  - n: 3
    tasks:
      - [transfer]                              # 取り出す
      - [rest]                                  # 粗熱を取る
      - [drain, "S:しっかり"]
  - n: 4
    tasks:
      - [drain]                                 # relative clause 油を切った (rule 2)
      - [add, "F:ツナ|ツナ缶", "A:鶏ガラスープの素", "A:ごま油", "A:塩", "F:白いりごま"]
      - [mix, "S:よく"]                          # 和える
  - n: 5
    # 〜と味がなじんでおいしい is a suggestion, not an instruction
    excluded: comment
