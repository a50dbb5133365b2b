# adverbs inside a state clause (こんがり色づいたら) are not coded
rule: "3a.11 adverbs inside a state clause"
recipe: |
  鶏むね肉のソテー
  [ingredients]
  鶏むね肉 1枚
  小麦粉 大さじ1
  サラダ油 大さじ1
  [steps]
  1. 鶏むね肉に小麦粉をまぶす。
  2. フライパンにサラダ油を熱し、1を並べて焼く。こんがり色づいたら裏返す。
expect:
  - n: 1
    tasks:
      - [sprinkle, "F:鶏むね肉", "F:小麦粉"]
  - n: 2
    tasks:
      - [heat, "E:フライパン", "A:サラダ油"]
      - [transfer, "F:@1"]
      - [bake]
      - [flip]                                      # no S:こんがり
