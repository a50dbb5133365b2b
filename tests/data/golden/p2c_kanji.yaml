# words written in kanji where the list has kana (茄子 for なす, 味噌 for みそ)
rule: "paper 2 database: kanji variant"
recipe: |
  なすとピーマンの味噌炒め
  [ingredients]
  なす 2本
  ピーマン 2個
  みそ 大さじ1
  [steps]
  1. 茄子は乱切り、ピーマンは一口大に切る。
  2. フライパンで茄子とピーマンを炒め、味噌を加えて絡める。
expect:
  - n: 1
    tasks:
      - [cut, "F:茄子|なす"]
      - [cut, "F:ピーマン"]
  - n: 2
    tasks:
      - [stir_fry, "E:フライパン", "F:茄子|なす", "F:ピーマン"]
      - [add, "A:味噌|みそ"]
      - [mix]
