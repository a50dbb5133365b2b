# ■ and ◆ leading marks are separate groups
rule: "group marks ■ and ◆"
recipe: |
  マッシュポテト
  [ingredients]
  じゃがいも 2個
  ■マヨネーズ 大さじ2
  ■塩 少々
  ◆パセリ 適量
  [steps]
  1. じゃがいもを茹でてつぶす。
  2. ■を加えて混ぜ、器に盛って◆を散らす。
expect:
  - n: 1
    tasks:
      - [parboil, "F:じゃがいも"]
      - [crush]
  - n: 2
    tasks:
      - [add, "A:マヨネーズ", "A:塩"]
      - [mix]
      - [transfer, "U:器|皿"]
      - [sprinkle, "F:パセリ"]
