# the paper's Example 2 kind of statement (what the author used this time, what else would do) is a comment
rule: "paper 1 unique expressions: difficult phrasing"
recipe: |
  えびの片栗粉まぶし
  [ingredients]
  えび 200g
  片栗粉 大さじ1
  [steps]
  1. えびの背ワタを取り、片栗粉をまぶす。
  2. 今回は冷凍のえびを使いましたが、生のえびでも大丈夫です。
expect:
  - n: 1
    tasks:
      - [trim, "F:えび"]
      - [sprinkle, "F:片栗粉"]
  - n: 2
    excluded: comment
