# 2のフライパン is E + F:@2; a reference is written as the number says (1を戻し入れ is @1 though the chicken was taken out in 2)
rule: "3a.10 reference as written"
recipe: |
  鶏の照り焼き
  [ingredients]
  鶏もも肉 1枚
  醤油 大さじ1
  みりん 大さじ1
  砂糖 小さじ1
  [steps]
  1. 鶏もも肉を一口大に切る。
  2. フライパンで1を焼き、焼き色がついたら皿に取り出す。
  3. 2のフライパンに醤油、みりん、砂糖を入れて煮立てる。
  4. 1を戻し入れて、たれを絡める。
expect:
  - n: 1
    tasks:
      - [cut, "F:鶏もも肉"]
  - n: 2
    tasks:
      - [bake, "E:フライパン", "F:@1"]           # 焼き、焼き色がついたら restates the bake (rule 2a)
      - [transfer, "U:皿"]
  - n: 3
    tasks:
      - [add, "E:フライパン", "F:@2", "A:醤油", "A:みりん", "A:砂糖"]
      - [boil]
  - n: 4
    tasks:
      - [add, "F:@1"]
      - [mix, "F:たれ"]                           # a recipe's own たれ is F
