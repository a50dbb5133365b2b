# intransitive temporal clauses of listed operations are tasks and code their subject; state clauses are not
rule: "3a.14 intransitive temporal clauses"
recipe: |
  チーズトースト
  [ingredients]
  食パン 1枚
  チーズ 1枚
  バター 10g
  [steps]
  1. フライパンにバターを入れて中火にかけ、バターが溶けたら食パンをのせる。
  2. 食パンにチーズをのせ、チーズが溶けたら火を止める。
  3. 焼き色がついたら皿に取り出す。
expect:
  - n: 1
    tasks:
      - [add, "E:フライパン", "A:バター"]
      - [heat, "C:medium"]
      - [dissolve, "A:バター"]
      - [transfer, "F:食パン"]
  - n: 2
    tasks:
      - [transfer, "F:食パン", "F:チーズ"]
      - [dissolve, "F:チーズ"]
      - [heat_off]
  - n: 3
    tasks:
      - [bake]                     # 焼き色がついたら is a bake (spec section 2), not a state clause
      - [transfer, "U:皿"]
