# Gold for m1-torimune-renji.json (webstyle14, writer m: a 作り置き / meal-prep blogger; written and annotated blind
# from the spec; CC0-1.0). The file is a CMS's REST API answer as it comes over the wire: the Recipe is the object at
# data.post.schema, and every non-ASCII character is a JSON \u escape (NOTES 5). HowToSteps `text` only; mark ☆.
id: m1-torimune-renji
recipe: m1-torimune-renji.json
steps:
  - n: 1
    tasks:
      - [trim, "F:鶏むね肉"]          # 皮を取り除き: what a trim removes is not coded (NOTES 14)
      - [cut, "T:包丁"]               # ? 包丁を入れる (listed cut): the knife coded as T; 開く has no row
  - n: 2
    tasks:
      - [add, "U:耐熱容器", "F:鶏肉|鶏むね肉"]
      - [knead, "A:砂糖", "A:塩"]     # もみ込む; の順に: not S
      - [sprinkle, "A:酒"]            # ふる
  - n: 3
    tasks:
      - [cover, "U:ラップ", "S:ふんわり"]   # ラップをする (webstyle13 NOTES 24: ふんわりと is S)
      - [microwave, "E:電子レンジ", "S:4分"]   # （600W）: a bracketed aside, power is not S
  - n: 4
    tasks:
      - [flip]                        # 上下を返す (webstyle13 NOTES 12)
      - [cover, "U:ラップ"]           # 再び: not S
      - [microwave, "S:3分"]          # 加熱する in a microwave step; さらに: not S
  - n: 5
    tasks:
      - [rest]                        # 粗熱が取れるまで置く: 置く for a time (rule 11)
    dropped: [comment]                # advice (〜のがコツ)
  - n: 6
    tasks:
      - [cut, "F:長ねぎ"]
      - [mix, "A:ごま油", "A:鶏ガラスープの素", "F:レモン汁", "A:黒こしょう"]   # ? ☆の残りの材料: the ☆ members other than the 長ねぎ already named; 作る has no row
  - n: 7
    tasks:
      - [cut, "F:鶏肉|鶏むね肉"]      # 1cm幅: a size
      - [transfer, "U:保存容器"]      # 並べる
      - [pour, "F:蒸し汁", "F:ねぎ塩だれ"]   # かける; the recipe's own liquid and sauce are F
  - n: 8
    excluded: comment                 # storage and PFC notes (2 sentences)
