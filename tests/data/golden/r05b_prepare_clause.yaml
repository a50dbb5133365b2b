# 用意し is not an operation: its U and T words attach to the next task (add), not to the later whisk
rule: "3a.5 clause with no operation (prepare)"
recipe: |
  メレンゲ
  [ingredients]
  卵白 2個分
  [steps]
  1. ボウルと泡立て器を用意し、卵白を入れてしっかり泡立てる。
expect:
  - n: 1
    tasks:
      - [add, "U:ボウル", "T:泡立て器", "F:卵白"]
      - [whisk, "S:しっかり"]
