# a short mention (肉) resolves to the listed ingredient (鶏もも肉)
rule: "short mention of a listed ingredient (meat)"
recipe: |
  チキンソテー
  [ingredients]
  鶏もも肉 1枚
  塩 少々
  サラダ油 小さじ1
  [steps]
  1. 鶏もも肉に塩をふる。
  2. フライパンにサラダ油を熱し、肉を中火で焼く。
  3. 肉を取り出して、食べやすく切る。
expect:
  - n: 1
    tasks:
      - [sprinkle, "F:鶏もも肉", "A:塩"]
  - n: 2
    tasks:
      - [heat, "E:フライパン", "A:サラダ油"]
      - [bake, "F:肉|鶏もも肉", "C:medium"]
  - n: 3
    tasks:
      - [transfer, "F:肉|鶏もも肉"]
      - [cut]
