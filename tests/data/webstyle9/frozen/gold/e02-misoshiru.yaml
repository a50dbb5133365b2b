# Gold for e02-misoshiru.txt (webstyle9, writer e: a school 家庭科 調理実習 handout; written and annotated blind from
# the spec; CC0-1.0). 「①」 numbers; a stock made from 煮干し in the pot.
id: e02-misoshiru
recipe: e02-misoshiru.txt
steps:
  - n: 1
    tasks:
      - [trim, "F:煮干し"]            # 頭とはらわたを取り除く
      - [cut]                         # さく (割く); the topic written once, coded on the first task (webstyle8 NOTES 14)
  - n: 2
    tasks:
      - [add, "E:鍋", "A:水", "F:煮干し"]   # ? 煮干し (dried fish for stock) typed F
      - [rest, "S:15分"]              # おく with a duration (rule 11)
  - n: 3
    tasks:
      - [heat, "C:medium"]            # 中火にかける
      - [boil]                        # 沸騰したら
      - [skim]                        # ? アクをすくい取る: a compound read as アクを取る
      - [simmer, "C:low", "S:5分"]
      - [transfer, "F:煮干し"]        # 取り出す
  - n: 4
    tasks:
      - [marinate, "F:わかめ|乾燥わかめ", "A:水"]   # 水につける
      - [transfer]                    # ? もどす (rehydrate): the listed 戻す as written (webstyle8 NOTES 11b)
      - [drain]                       # 水気をしぼる
      - [cut, "F:豆腐"]               # さいの目: a shape
      - [cut, "F:ねぎ|長ねぎ"]        # 小口切り
  - n: 5
    tasks:
      - [add, "A:だし", "F:豆腐", "F:わかめ|乾燥わかめ"]   # ? だし as a destination keeps its type A (rule 5 names foods)
      - [boil]                        # 再び沸騰したら: another operation in between (rule 13)
      - [heat]                        # 火を弱める, no level word
  - n: 6
    tasks:
      - [transfer, "A:みそ", "T:お玉"]   # お玉に取る (取る into something)
      - [mix, "A:だし"]               # ? 溶きのばす: a compound, the first verb 溶く (rule 4)
      - [add]
  - n: 7
    tasks:
      - [add, "F:ねぎ|長ねぎ"]
      - [heat_off]                    # ? 煮立つ直前に: before boiling, no task
    dropped: [comment]                # a warning; 煮立たせない is negated
  - n: 8
    tasks:
      - [transfer, "U:おわん"]        # 盛り付ける; 試食する: no task
