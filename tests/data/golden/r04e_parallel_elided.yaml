# a parallel construction with an elided verb gives one task per food
rule: "3a.4 parallel construction with elided verb"
recipe: |
  野菜の下ごしらえ
  [ingredients]
  にんじん 1/2本
  ピーマン 2個
  玉ねぎ 1/2個
  にんにく 1片
  [steps]
  1. にんじんは千切りに、ピーマンは細切りにする。
  2. 玉ねぎはみじん切り、にんにくは薄切りにする。
expect:
  - n: 1
    tasks:
      - [cut, "F:にんじん"]
      - [cut, "F:ピーマン"]
  - n: 2
    tasks:
      - [cut, "F:玉ねぎ"]
      - [cut, "F:にんにく"]
