# credits and sources are comment; pointers to other recipes (レシピID, こちらもどうぞ, ブログ) are reference
rule: "3a.16 editorial lines and pointers"
recipe: |
  きゅうりの浅漬け
  [ingredients]
  きゅうり 2本
  塩 小さじ1/2
  [steps]
  1. きゅうりは乱切りにし、塩をふって10分ほど置く。
  2. 他の副菜レシピもどうぞ！
  3. （『家庭の漬物』より転載）
expect:
  - n: 1
    tasks:
      - [cut, "F:きゅうり"]
      - [sprinkle, "A:塩"]
      - [rest, "S:10分"]
  - n: 2
    excluded: reference
  - n: 3
    excluded: comment
