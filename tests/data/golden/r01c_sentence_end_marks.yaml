# a 。 inside （） does not end the sentence; ! ends one (so 完成! is its own dropped sentence)
rule: "3a.1 sentence ends and brackets"
recipe: |
  豚キャベツ炒め
  [ingredients]
  豚バラ肉 150g
  キャベツ 1/4個
  [steps]
  1. フライパンで豚バラ肉を炒める（焦げやすいので注意。）
  2. キャベツを加えて強火でさっと炒める!完成!
expect:
  - n: 1
    tasks:
      - [stir_fry, "E:フライパン", "F:豚バラ肉"]   # the aside belongs to the sentence and gives no codes: nothing dropped
  - n: 2
    tasks:
      - [add, "F:キャベツ"]
      - [stir_fry, "C:high", "S:さっと"]
    dropped: [not-procedure]
