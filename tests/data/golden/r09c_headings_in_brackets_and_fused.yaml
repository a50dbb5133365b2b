# step headings in brackets or between marks, and fused headings followed by an adnominal, a verb, a step
# reference or a heading noun (issue 8 item 1)
rule: "3a.9 step titles in brackets and fused without a separator"
recipe: |
  豚肉とキャベツのみそ炒め
  [ingredients]
  豚こま切れ肉 200g
  キャベツ 1/4個
  みそ 大さじ1
  サラダ油 大さじ1
  [steps]
  1. 【下ごしらえ】キャベツはざく切りにする。
  2. ＜肉を焼く＞フライパンにサラダ油を熱し、豚肉を焼く。
  3. キャベツを炒める同じフライパンにキャベツを加えて炒める。
  4. 仕上げる2の豚肉を戻し入れ、みそを加えて炒め合わせる。
  5. 盛り付ける器に盛る。
expect:
  - n: 1
    tasks:
      - [cut, "F:キャベツ"]
    dropped: [not-procedure]
  - n: 2
    tasks:
      - [heat, "E:フライパン", "A:サラダ油"]
      - [bake, "F:豚肉|豚こま切れ肉"]
    dropped: [not-procedure]
  - n: 3
    tasks:
      - [add, "E:フライパン", "F:キャベツ"]
      - [stir_fry]
    dropped: [not-procedure]
  - n: 4
    tasks:
      - [add, "F:@2|豚肉|豚こま切れ肉"]
      - [add, "A:みそ"]
      - [stir_fry]
    dropped: [not-procedure]
  - n: 5
    tasks:
      - [transfer, "U:器|皿"]
    dropped: [not-procedure]
