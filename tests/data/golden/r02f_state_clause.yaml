# a state clause (色が変わったら) gives no task and its food is not coded
rule: "3a.2b state clause"
recipe: |
  豚もやし炒め
  [ingredients]
  豚こま切れ肉 150g
  もやし 1袋
  ごま油 小さじ2
  [steps]
  1. フライパンにごま油を熱し、豚こま切れ肉を炒める。
  2. 肉の色が変わったら、もやしを加えてさっと炒める。
expect:
  - n: 1
    tasks:
      - [heat, "E:フライパン", "A:ごま油"]
      - [stir_fry, "F:豚こま切れ肉"]
  - n: 2
    tasks:
      - [add, "F:もやし"]                          # no F:肉 from the state clause
      - [stir_fry, "S:さっと"]
