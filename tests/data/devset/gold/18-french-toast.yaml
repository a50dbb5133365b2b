id: 18-french-toast
recipe: 18-french-toast.txt
steps:
  - n: 1
    tasks:
      # 卵液の材料 names the group 【卵液】: its members in list order
      - [add, "U:バット", "F:卵", "F:牛乳", "A:砂糖"]
      - [mix, "T:泡立て器", "S:よく"]
  - n: 2
    tasks:
      - [cut, "F:食パン|食パン(4枚切り)"]
      - [marinate, "F:@1"]                      # 浸す; @1 as a destination
      - [cover]                                 # ラップをする
      - [rest, "E:冷蔵庫", "S:一晩"]             # 置く with a duration; judgement: 冷蔵庫 is E
    dropped: [comment]                          # 途中で一度裏返すと… is advice (〜と + result)
  - n: 3
    tasks:
      - [heat, "E:フライパン", "C:low"]
      - [dissolve, "A:バター"]                   # 溶かす
  - n: 4
    tasks:
      - [transfer, "F:@2|パン"]
      - [cover]
      - [bake, "C:low", "S:5分"]
  - n: 5
    tasks:
      # こんがり stands inside the state clause 焼き色がついたら: not coded (rule 11)
      - [flip]
      - [bake, "S:3分"]
  - n: 6
    tasks:
      - [transfer, "U:器"]
      - [sprinkle, "A:粉砂糖"]                   # optional clause kept; 粉砂糖 is a sugar (A)
