# quoted words of the cook, tips lines, explanations and advice are comment; 〜ようなら, 〜場合は, 〜ていたら are conditional
rule: "2 exclusion comment: web-style commentary and conditionals"
recipe: |
  豚肉の生姜焼き
  [ingredients]
  豚肉 200g
  しょうが 1かけ
  サラダ油 大さじ1
  水 大さじ2
  [steps]
  1. フライパンにサラダ油を熱し、豚肉を並べて焼く。「ここで触りすぎないのがコツです。」
  2. POINT 強火にしないこと。
  3. 焼き色をつけることで、香ばしさが出ます。
  4. 焦げていたら水を足す。
  5. しょうがをすりおろして加え、全体にからめる。
expect:
  - n: 1
    tasks:
      - [heat, "E:フライパン", "A:サラダ油"]
      - [transfer, "F:豚肉"]
      - [bake]
    dropped: [comment]
  - n: 2
    excluded: comment
  - n: 3
    excluded: comment
  - n: 4
    excluded: conditional
  - n: 5
    tasks:
      - [grate, "F:しょうが"]
      - [add]
      - [mix]
