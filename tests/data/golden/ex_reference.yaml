# a sentence that points to another recipe is excluded as reference
rule: "2 exclusion reference"
recipe: |
  ポークソテー
  [ingredients]
  豚ロース肉 2枚
  塩 少々
  こしょう 少々
  [steps]
  1. 豚ロース肉の筋を切り、塩とこしょうをふる。
  2. フライパンで両面を焼く。
  3. ソースの作り方は「基本のトマトソース」のレシピを参照してください。
expect:
  - n: 1
    tasks:
      - [cut, "F:豚ロース肉"]
      - [sprinkle, "A:塩", "A:こしょう"]
  - n: 2
    tasks:
      - [bake, "E:フライパン"]
  - n: 3
    excluded: reference
