# a sentence that mixes a comment (熱いうちに召し上がれ) with actions keeps the actions and drops nothing
rule: "paper 3 redundant comments: comment mixed with an action"
recipe: |
  かけうどん
  [ingredients]
  うどん 1玉
  めんつゆ 適量
  [steps]
  1. うどんを茹でて湯を切る。
  2. 器に盛ってめんつゆをかけ、熱いうちに召し上がれ！
expect:
  - n: 1
    tasks:
      - [parboil, "F:うどん"]
      - [drain]
  - n: 2
    tasks:
      - [transfer, "U:器|皿"]
      - [pour, "A:めんつゆ"]
