id: 08-purin
recipe: 08-purin.txt
steps:
  - n: 1
    tasks:
      - [add, "E:小鍋|鍋", "A:砂糖", "A:水"]
      - [heat, "C:medium"]                       # 中火にかける
    dropped: [not-procedure]                     # カラメルを作ります (作る is not an operation)
  - n: 2
    tasks:
      # ゆする is not an operation: its E word 鍋 attaches to the next task (rule 5)
      - [heat, "E:鍋"]                           # 加熱する
      - [heat_off]                               # 濃い茶色になったら is a state clause
      - [add, "A:熱湯|湯"]
    dropped: [comment]                           # はねるので気をつけて！
  - n: 3
    tasks:
      # カラメル: the intermediate product of steps 1-2 (F); 熱いうちに gives no code
      - [pour, "F:カラメル", "U:プリンカップ"]
  - n: 4
    tasks:
      - [add, "E:鍋", "F:牛乳", "A:砂糖"]
      - [heat, "C:low"]                          # 温める
      - [heat_off]                               # 砂糖が溶けたら: 溶ける is a state verb (溶かす would be dissolve)
  - n: 5
    tasks:
      - [mix, "U:ボウル", "F:卵"]
      - [add, "F:@4", "S:少しずつ"]
      - [mix]
  - n: 6
    tasks:
      - [drain, "U:ザル"]                        # 漉す
      - [pour, "U:カップ", "F:@3"]               # a container named with a reference (rule 10)
      - [cover]                                  # アルミホイル is none of the code types
  - n: 7
    tasks:
      - [add, "E:鍋", "A:湯"]
      - [transfer, "U:カップ"]
      - [cover]
      - [steam, "C:low", "S:12分"]
  - n: 8
    tasks:
      - [heat_off]
      - [rest, "S:10分"]                         # 置く with a duration (rule 11)
      - [rest]                                   # 粗熱が取れたら
      - [rest, "E:冷蔵庫", "S:2時間"]             # judgement: 冷蔵庫 is E
