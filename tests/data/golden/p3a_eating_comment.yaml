# the paper's Example 3 kind: a serving suggestion (〜ても美味しい) is a comment though it holds a food and a pour verb
rule: "paper 3 redundant comments: serving suggestion"
recipe: |
  湯豆腐
  [ingredients]
  豆腐 1丁
  ポン酢 適量
  [steps]
  1. 豆腐を食べやすい大きさに切って器に盛る。
  2. 食べるときにポン酢をかけても美味しいです。
expect:
  - n: 1
    tasks:
      - [cut, "F:豆腐"]
      - [transfer, "U:器|皿"]
  - n: 2
    excluded: comment
