# a step with no Japanese and no cooking content (only symbols) is excluded as no-cooking
rule: "step with no Japanese"
recipe: |
  バナナミルク
  [ingredients]
  バナナ 1本
  牛乳 200ml
  [steps]
  1. バナナをボウルに入れ、フォークでつぶす。
  2. 牛乳を加えてよく混ぜる。
  3. ♪♪♪
expect:
  - n: 1
    tasks:
      - [add, "F:バナナ", "U:ボウル"]
      - [crush, "T:フォーク"]
  - n: 2
    tasks:
      - [add, "F:牛乳"]
      - [mix, "S:よく"]
  - n: 3
    excluded: no-cooking
