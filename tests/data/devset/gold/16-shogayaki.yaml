id: 16-shogayaki
recipe: 16-shogayaki.txt
steps:
  - n: 1
    tasks:
      - [grate, "F:しょうが"]
      # Aの材料 names group A: every member in list order
      - [mix, "F:しょうが", "A:醤油", "A:みりん", "A:酒", "A:砂糖"]
  - n: 2
    tasks:
      - [cut, "F:キャベツ"]
      - [marinate, "A:水"]
      - [drain, "S:よく"]                       # 水気 (what drain removes) is not coded
  - n: 3
    tasks:
      - [sprinkle, "F:豚肉|豚ロース薄切り肉", "F:薄力粉"]   # a food named as a destination (rule 5)
  - n: 4
    tasks:
      - [heat, "E:フライパン", "A:サラダ油", "C:medium"]    # 大さじ1 is a quantity
      - [transfer, "F:豚肉|豚ロース薄切り肉"]               # 並べ入れる → 並べる (rule 4)
  - n: 5
    tasks:
      - [bake]                                  # 焼き色がつくまで焼く is one bake
      - [wipe]                                  # 余分な油 is what wipe removes: not coded
  - n: 6
    tasks:
      - [add, "F:しょうが", "A:醤油", "A:みりん", "A:酒", "A:砂糖"]   # (A) is the same group
      - [simmer]                                # 煮からめる; 汁気がなくなるまで is a state clause
    dropped: [comment]                          # 〜気をつけましょう: advice
  - n: 7
    tasks:
      - [transfer, "U:器", "F:キャベツ"]
