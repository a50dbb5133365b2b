# 焼き、焼き目がついたら裏返す is one bake then flip; 焼き色がつくまで焼く is one bake
rule: "3a.2a restated operation"
recipe: |
  チキンソテー
  [ingredients]
  鶏もも肉 1枚
  サラダ油 小さじ1
  [steps]
  1. フライパンにサラダ油をひき、鶏もも肉を中火で焼き、焼き目がついたら裏返す。
  2. 弱火にして、焼き色がつくまで焼く。
expect:
  - n: 1
    tasks:
      - [add, "E:フライパン", "A:サラダ油"]      # 油をひく is add
      - [bake, "F:鶏もも肉", "C:medium"]
      - [flip]
  - n: 2
    tasks:
      - [heat, "C:low"]                            # 弱火にする
      - [bake]
