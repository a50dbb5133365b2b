# 並べ入れる takes the first verb: transfer; 熱した before a cookware noun is C:heated on the task that uses it
rule: "3a.4 narabe-ireru compound"
recipe: |
  焼き餃子
  [ingredients]
  餃子 12個
  サラダ油 大さじ1
  水 50ml
  [steps]
  1. 熱したフライパンにサラダ油をひき、餃子を並べ入れる。
  2. 水を回し入れて蓋をし、中火で5分蒸し焼きにする。
expect:
  - n: 1
    tasks:
      - [add, "C:heated", "E:フライパン", "A:サラダ油"]
      - [transfer, "F:餃子"]
  - n: 2
    tasks:
      - [pour, "A:水"]
      - [cover]
      - [bake, "C:medium", "S:5分"]
