# a half-width <ソース> header: 「ソースの材料」 is every listed sauce ingredient
rule: "group header <X> referred to by name"
recipe: |
  ポークチャップ
  [ingredients]
  豚ロース肉 2枚
  塩 少々
  <ソース>
  ケチャップ 大さじ2
  ウスターソース 大さじ1
  [steps]
  1. 豚ロース肉に塩をふり、フライパンで両面を焼いて皿に盛る。
  2. 同じフライパンにソースの材料を入れてひと煮立ちさせ、1にかける。
expect:
  - n: 1
    tasks:
      - [sprinkle, "F:豚ロース肉", "A:塩"]
      - [bake, "E:フライパン"]
      - [transfer, "U:皿"]
  - n: 2
    tasks:
      - [add, "E:フライパン", "A:ケチャップ", "A:ウスターソース"]
      - [boil]
      - [pour, "F:@1"]
