# ● in a step stands for every ● ingredient (A and F types kept apart)
rule: "group mark ●"
recipe: |
  ほうれん草のごま和え
  [ingredients]
  ほうれん草 1束
  ●すりごま 大さじ2
  ●砂糖 小さじ2
  ●醤油 小さじ2
  [steps]
  1. ほうれん草を茹でて水気を絞り、3cm長さに切る。
  2. ボウルに●を混ぜ合わせ、1を加えて和える。
expect:
  - n: 1
    tasks:
      - [parboil, "F:ほうれん草"]
      - [drain]
      - [cut]
  - n: 2
    tasks:
      - [mix, "U:ボウル", "F:すりごま", "A:砂糖", "A:醤油"]
      - [add, "F:@1"]
      - [mix]
