# short mentions ねぎ for 長ねぎ and 豚肉 for 豚バラ薄切り肉
rule: "short mention of a listed ingredient (leek, pork)"
recipe: |
  豚ねぎ塩炒め
  [ingredients]
  豚バラ薄切り肉 150g
  長ねぎ 1本
  ごま油 小さじ1
  塩 少々
  [steps]
  1. ねぎは斜め切りにし、豚肉は3cm幅に切る。
  2. フライパンにごま油を熱し、豚肉を炒める。
  3. ねぎを加えて炒め合わせ、塩をふる。
expect:
  - n: 1
    tasks:
      - [cut, "F:ねぎ|長ねぎ"]
      - [cut, "F:豚肉|豚バラ薄切り肉"]
  - n: 2
    tasks:
      - [heat, "E:フライパン", "A:ごま油"]
      - [stir_fry, "F:豚肉|豚バラ薄切り肉"]
  - n: 3
    tasks:
      - [add, "F:ねぎ|長ねぎ"]
      - [stir_fry]
      - [sprinkle, "A:塩"]
