# a (A) header written half-width answers to （Ａ） written full-width in a step
rule: "group header (A) with full-width reference"
recipe: |
  コールスロー
  [ingredients]
  キャベツ 1/4個
  (A)
  酢 大さじ2
  砂糖 大さじ1
  塩 小さじ1/2
  [steps]
  1. キャベツを千切りにしてボウルに入れる。
  2. （Ａ）を加えてよく混ぜ、15分置く。
expect:
  - n: 1
    tasks:
      - [cut, "F:キャベツ"]
      - [add, "U:ボウル"]
  - n: 2
    tasks:
      - [add, "A:酢", "A:砂糖", "A:塩"]
      - [mix, "S:よく"]
      - [rest, "S:15分"]
