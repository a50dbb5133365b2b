# Gold for h07-range-custard.txt (webstyle4, writer h: home cook; written and annotated blind from the spec; CC0-1.0).
id: h07-range-custard
recipe: h07-range-custard.txt
steps:
  - n: 1
    tasks:
      - [add, "U:耐熱ボウル|ボウル|ボール", "F:卵黄", "A:砂糖"]
      - [mix, "T:泡立て器", "S:よく"]   # the until-whitish clause is a state clause
  - n: 2
    tasks:
      - [add, "F:薄力粉"]   # ? sift-in compound: the sift verb has no operation, so the 入れる half decides (rule 4, NOTES 10)
      - [mix]
  - n: 3
    tasks:
      - [add, "F:牛乳", "S:少しずつ"]
      - [mix]               # 〜ながら gives its own task (rule 2)
  - n: 4
    tasks:
      - [cover, "U:ラップ", "S:ふんわり"]
      - [microwave, "E:電子レンジ", "S:1分30秒"]   # the bracketed power gives no codes (rule 1, rule 7)
      - [transfer]          # take out
      - [mix, "S:よく"]
      - [cover, "U:ラップ"]
      - [microwave, "E:レンジ|電子レンジ", "S:1分"]
      - [mix, "S:よく"]
    dropped: [comment]      # ポイント line
  - n: 5
    tasks:
      # thickened clause: state; the while-hot clause has no operation
      - [add, "A:バター", "A:バニラオイル"]
      - [mix]
  - n: 6
    tasks:
      - [transfer, "U:バット"]
      - [cover, "U:ラップ", "S:ぴったりと|ぴったり"]   # ? close-fitting, read as a manner adverb on the cover (NOTES 13)
      - [rest]              # ? cooled-down clause (rule 3); the chilling after it is a new instruction, not a restatement
      - [rest, "E:冷蔵庫"]
    dropped: [conditional]
