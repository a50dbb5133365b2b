# a sentence with no cooking content is dropped as no-cooking, though 洗い物 contains the wash verb
rule: "step with no cooking content"
recipe: |
  ゆで卵
  [ingredients]
  卵 2個
  [steps]
  1. 鍋に卵と水を入れて火にかける。その間に洗い物を片付ける。
  2. 深呼吸して気持ちを落ち着ける。
  3. 沸騰したら中火で10分茹でる。
expect:
  - n: 1
    tasks:
      - [add, "E:鍋", "F:卵", "A:水"]
      - [heat]
    dropped: [no-cooking]
  - n: 2
    excluded: no-cooking
  - n: 3
    tasks:
      - [boil]
      - [parboil, "C:medium", "S:10分"]
