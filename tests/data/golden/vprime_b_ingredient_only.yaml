# a sentence naming only an ingredient (仕上げにごま油。) gets the complemented add
rule: "complemented V' (ingredient only)"
recipe: |
  もやしのナムル
  [ingredients]
  もやし 1袋
  塩 少々
  ごま油 小さじ1
  [steps]
  1. もやしをさっと茹でて水気を切る。
  2. ボウルに移して塩をふる。仕上げにごま油。
expect:
  - n: 1
    tasks:
      - [parboil, "F:もやし", "S:さっと"]
      - [drain]
  - n: 2
    tasks:
      - [transfer, "U:ボウル"]
      - [sprinkle, "A:塩"]
      - [add, "A:ごま油"]
