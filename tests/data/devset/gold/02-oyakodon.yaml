id: 02-oyakodon
recipe: 02-oyakodon.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:鶏肉|鶏もも肉"]
      - [cut, "F:玉ねぎ"]
  - n: 2
    tasks:
      - [crack, "F:卵", "U:ボウル"]    # 割り入れる is crack (rule 4)
      - [mix, "S:軽く"]
    dropped: [comment]               # 混ぜすぎないのがポイント♪ is advice
  - n: 3
    tasks:
      - [add, "E:フライパン", "A:水", "A:めんつゆ|めんつゆ(3倍濃縮)", "A:砂糖"]
      - [heat, "C:medium"]
      - [boil]
      - [add, "F:@1"]
  - n: 4
    tasks:
      # 火が通るまで is a state clause; its food 鶏肉 is not coded
      - [simmer, "S:5分"]
  - n: 5
    tasks:
      - [pour, "F:@2|卵"]
      - [cover]
      - [simmer, "S:30秒"]
      - [add, "F:卵"]
      - [heat_off]
  - n: 6
    tasks:
      - [transfer, "U:丼", "F:ご飯"]
      - [transfer, "F:@5"]
  - n: 7
    excluded: conditional            # the step's only action is optional (お好みで)
