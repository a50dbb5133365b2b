# step headings joined to the text by a space, a full-width space, nothing, or after a repeated number (issue 8 item 1)
rule: "3a.9 step titles fused to the first sentence"
recipe: |
  野菜のスープ
  [ingredients]
  玉ねぎ 1個
  にんじん 1本
  牛乳 200ml
  サラダ油 大さじ1
  [steps]
  1. 野菜を切る 玉ねぎは薄切り、にんじんはいちょう切りにする。
  2. 野菜を炒める　鍋にサラダ油を熱し、玉ねぎとにんじんを炒める。
  3. 牛乳を加えて煮る牛乳を加えて弱火で煮る。
  4. 4. 器に盛る。
expect:
  - n: 1
    tasks:
      - [cut, "F:玉ねぎ"]
      - [cut, "F:にんじん"]
    dropped: [not-procedure]
  - n: 2
    tasks:
      - [heat, "E:鍋", "A:サラダ油"]
      - [stir_fry, "F:玉ねぎ", "F:にんじん"]
    dropped: [not-procedure]
  - n: 3
    tasks:
      - [add, "F:牛乳"]
      - [simmer, "C:low"]
    dropped: [not-procedure]
  - n: 4
    tasks:
      - [transfer, "U:器|皿"]
