# a 【A】 header groups the lines below it until a blank line: Aを… does not include ご飯
rule: "group header 【A】 ended by a blank line"
recipe: |
  豚丼
  [ingredients]
  豚こま切れ肉 200g
  玉ねぎ 1/2個
  【A】
  醤油 大さじ2
  みりん 大さじ2
  砂糖 大さじ1

  ご飯 2膳
  [steps]
  1. 玉ねぎを薄切りにする。
  2. 鍋にAを煮立て、豚こま切れ肉と玉ねぎを入れて煮る。
  3. 器にご飯を盛り、2をのせる。
expect:
  - n: 1
    tasks:
      - [cut, "F:玉ねぎ"]
  - n: 2
    tasks:
      - [boil, "E:鍋", "A:醤油", "A:みりん", "A:砂糖"]
      - [add, "F:豚こま切れ肉", "F:玉ねぎ"]
      - [simmer]
  - n: 3
    tasks:
      - [transfer, "U:器|皿", "F:ご飯"]
      - [transfer, "F:@2"]
