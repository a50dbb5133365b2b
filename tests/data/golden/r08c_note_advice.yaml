# advice in a ※ note worded with 〜とよい is a comment, even with a cooking verb in it
rule: "3a.8 note advice is comment"
recipe: |
  さばの塩焼き
  [ingredients]
  さば 2切れ
  塩 少々
  [steps]
  1. さばに塩をふり、10分置く。
  2. フライパンで両面を中火で焼く。※皮目から焼くとよい。
expect:
  - n: 1
    tasks:
      - [sprinkle, "F:さば", "A:塩"]
      - [rest, "S:10分"]
  - n: 2
    tasks:
      - [bake, "E:フライパン", "C:medium"]
    dropped: [comment]
