# an optional clause inside a sentence with another action is kept; a sentence of only あれば… is conditional
rule: "3a.8 optional clause kept"
recipe: |
  ケチャップライス
  [ingredients]
  ご飯 300g
  ケチャップ 大さじ2
  パセリ 適量
  [steps]
  1. ご飯を皿に盛り、お好みでケチャップをかける。
  2. あればパセリを散らす。
expect:
  - n: 1
    tasks:
      - [transfer, "F:ご飯", "U:皿"]
      - [pour, "A:ケチャップ"]
  - n: 2
    excluded: conditional
