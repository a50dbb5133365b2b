# 卵3個 is a quantity (no code), 1を is a reference
rule: "3a.10 reference versus quantity"
recipe: |
  だし巻き卵の卵液
  [ingredients]
  だし 大さじ3
  醤油 小さじ1
  卵 3個
  [steps]
  1. だしと醤油を混ぜ合わせる。
  2. ボウルに卵3個を割り入れ、1を加えて溶きほぐす。
expect:
  - n: 1
    tasks:
      - [mix, "A:だし", "A:醤油"]
  - n: 2
    tasks:
      - [crack, "U:ボウル", "F:卵"]
      - [add, "F:@1"]
      - [mix]
