# a step of only tasting is excluded as no-cooking
rule: "3a.8 tasting only step"
recipe: |
  かき玉スープ
  [ingredients]
  水 400ml
  鶏ガラスープの素 小さじ2
  卵 1個
  [steps]
  1. 鍋に水と鶏ガラスープの素を入れて煮立てる。
  2. 卵を溶いて回し入れる。
  3. 味をみる。
expect:
  - n: 1
    tasks:
      - [add, "E:鍋", "A:水", "A:鶏ガラスープの素"]
      - [boil]
  - n: 2
    tasks:
      - [mix, "F:卵"]
      - [pour]
  - n: 3
    excluded: no-cooking
