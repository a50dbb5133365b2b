# ＊ in a step stands for every ingredient listed with * (half- and full-width are the same mark), in list order
rule: "group mark ＊ / *"
recipe: |
  肉そぼろ
  [ingredients]
  豚ひき肉 150g
  *醤油 大さじ1
  *酒 大さじ1
  *砂糖 小さじ2
  [steps]
  1. フライパンで豚ひき肉を炒める。
  2. ＊を入れて汁気がなくなるまで炒める。
expect:
  - n: 1
    tasks:
      - [stir_fry, "E:フライパン", "F:豚ひき肉"]
  - n: 2
    tasks:
      - [add, "A:醤油", "A:酒", "A:砂糖"]
      - [stir_fry]                                  # 汁気がなくなるまで is a state clause
