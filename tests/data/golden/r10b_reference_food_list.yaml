# ①のキャベツ is one code F:@1|キャベツ; a reference introducing a list applies to each food; ②に is F:@2
rule: "3a.10 reference naming foods"
recipe: |
  回鍋肉風
  [ingredients]
  キャベツ 1/4個
  にんじん 1/3本
  豚バラ肉 150g
  [steps]
  ① キャベツはざく切り、にんじんは短冊切りにする。
  ② フライパンで豚バラ肉を炒める。
  ③ ②に①のキャベツ、にんじんを加えて炒め合わせる。
expect:
  - n: 1
    tasks:
      - [cut, "F:キャベツ"]
      - [cut, "F:にんじん"]
  - n: 2
    tasks:
      - [stir_fry, "E:フライパン", "F:豚バラ肉"]
  - n: 3
    tasks:
      - [add, "F:@2", "F:@1|キャベツ", "F:@1|にんじん"]
      - [stir_fry]
