# a header beginning with a mark (【☆調味料】) answers to both ☆ and 調味料
rule: "group header with a mark and a name"
recipe: |
  麻婆なす
  [ingredients]
  なす 2本
  豚ひき肉 100g
  【☆調味料】
  味噌 大さじ1
  砂糖 大さじ1
  酒 大さじ1
  [steps]
  1. なすを乱切りにする。
  2. ☆を混ぜ合わせておく。
  3. フライパンで豚ひき肉となすを炒め、調味料を加えて炒め合わせる。
expect:
  - n: 1
    tasks:
      - [cut, "F:なす"]
  - n: 2
    tasks:
      - [mix, "A:味噌", "A:砂糖", "A:酒"]
  - n: 3
    tasks:
      - [stir_fry, "E:フライパン", "F:豚ひき肉", "F:なす"]
      - [add, "A:味噌", "A:砂糖", "A:酒"]
      - [stir_fry]
