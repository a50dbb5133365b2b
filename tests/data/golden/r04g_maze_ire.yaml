# 混ぜ入れる takes the first verb: mix (rule 4 lists only 戻し入れる as add); ご飯に is a destination food
rule: "3a.4 maze-ireru compound"
recipe: |
  大葉ご飯
  [ingredients]
  ご飯 300g
  大葉 5枚
  白ごま 小さじ1
  [steps]
  1. 大葉を千切りにする。
  2. 温かいご飯に大葉と白ごまを混ぜ入れる。
expect:
  - n: 1
    tasks:
      - [cut, "F:大葉"]
  - n: 2
    tasks:
      - [mix, "F:ご飯", "F:大葉", "F:白ごま"]
