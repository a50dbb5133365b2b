# 〜しましょう advice after the instruction is a comment
rule: "3a.8 shimashou advice is comment"
recipe: |
  ホットミルク
  [ingredients]
  牛乳 200ml
  砂糖 小さじ1
  [steps]
  1. 鍋に牛乳と砂糖を入れて弱火で温める。焦がさないように気をつけましょう。
expect:
  - n: 1
    tasks:
      - [add, "E:鍋", "F:牛乳", "A:砂糖"]
      - [heat, "C:low"]
    dropped: [comment]
