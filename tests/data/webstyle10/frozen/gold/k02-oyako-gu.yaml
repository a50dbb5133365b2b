# Gold for k02-oyako-gu.txt (webstyle10, writer k: a restaurant prep card; written and annotated blind from the
# spec; CC0-1.0). Group 【割り下】 named 「割り下の材料」 in step 3.
id: k02-oyako-gu
recipe: k02-oyako-gu.txt
steps:
  - n: 1
    tasks:
      - [trim, "F:鶏もも肉"]          # 脂と筋を取り除く: what is trimmed is not coded (as webstyle9 e03 へたと種)
      - [cut]                         # 2cm角: a size
    dropped: [not-procedure]          # ? 【仕込み】 a phase title fused to the sentence (rule 9, webstyle9 NOTES 3)
  - n: 2
    tasks:
      - [cut, "F:玉ねぎ"]             # 5mm幅の薄切り, the verb shared (rule 4)
      - [cut, "F:三つ葉"]
  - n: 3
    tasks:
      - [add, "E:寸胴鍋", "A:だし", "A:しょうゆ", "A:みりん", "A:砂糖"]   # 割り下の材料: the group
      - [heat, "C:high"]              # 強火にかける
      - [boil]                        # 煮立てる
  - n: 4
    tasks:
      - [add, "F:玉ねぎ"]
      - [simmer, "C:medium", "S:5分"]
  - n: 5
    tasks:
      - [add, "F:鶏肉|鶏もも肉"]
      - [skim]                        # ? アクをすくう as アクを取る (rule 15)
      - [simmer, "S:10分"]
    dropped: [comment]                # ? a core-temperature target with no verb: a guide
  - n: 6
    tasks:
      - [transfer, "U:バット"]
      - [rest, "A:氷水"]              # ? 急冷する as 冷やす (rule 15); 氷水で: the medium
    dropped: [comment]                # 20℃以下にすること: にする has no row; a target
  - n: 7
    tasks:
      - [transfer, "E:親子鍋", "F:具", "T:お玉"]   # ? 取る into something; 親子鍋 typed E (a small pan on the heat)
      - [heat, "C:medium"]            # 温める
    dropped: [not-procedure]          # ? 【営業時】 a phase title (rule 9)
  - n: 8
    tasks:
      - [pour, "F:溶き卵|卵"]         # 回し入れる
      - [cover]
      - [heat, "S:30秒"]              # 火を通す
  - n: 9
    tasks:
      - [heat_off]
      - [sprinkle, "F:三つ葉"]
      - [transfer, "U:丼", "F:ご飯"]  # のせる; ご飯に: a food as destination (rule 5); 滑らせるように: manner, no code
  - n: 10
    tasks:
      - [mix, "F:卵"]                 # ? 溶く; a kitchen rule worded as an instruction, kept (webstyle9 e03 2)
    dropped: [comment]                # 作り置き厳禁
