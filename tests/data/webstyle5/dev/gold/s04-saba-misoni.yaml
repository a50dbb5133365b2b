# Gold for s04-saba-misoni.txt (webstyle5, writer s: seasoning maker; written and annotated blind from the spec;
# CC0-1.0). Steps are blocks separated by blank lines; headings stand on their own line after the step number.
id: s04-saba-misoni
recipe: s04-saba-misoni.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:さば|さば（切り身）"]   # ? 切り込みを入れる (make a slit) read as cut, like 包丁を入れる (section 3); 皮目 only locates
      - [pour, "A:熱湯|湯", "S:さっと"]
      - [transfer, "A:冷水|水"]    # 冷水にとる is transfer
      - [wipe]                     # 水け not coded (rule 6)
    dropped: [not-procedure]       # heading line (rule 9)
  - n: 2
    tasks:
      - [cut, "F:しょうが"]
      - [cut, "F:長ねぎ"]
  - n: 3
    tasks:
      - [add, "E:鍋", "A:水", "A:酒", "A:砂糖", "A:しょうゆ", "F:しょうが"]   # ? 【A】のみそ以外の材料: the group without its miso (NOTES 15)
      - [boil]                     # 煮立てる
      - [transfer, "F:さば|さば（切り身）"]   # 並べ入れる (rule 4); 皮目を上にして only locates
    dropped: [not-procedure]
  - n: 4
    tasks:
      - [boil]                     # 再び煮立ったら after another operation (the transfer) is a task (rule 13)
      - [skim]
      - [add, "F:長ねぎ"]
      - [cover, "U:クッキングシート"]
      - [simmer, "C:medium", "S:10分"]
  - n: 5
    tasks:
      - [cover]                    # lid off
      - [mix, "F:煮汁", "A:マルミだし入り合わせみそ|だし入り合わせみそ|合わせみそ|みそ"]   # 溶きのばす: the first verb (溶く, mix) decides (rule 4); 少々 is a quantity
      - [add]
      - [pour, "T:スプーン", "F:煮汁", "F:さば|さば（切り身）"]   # the fish is the destination food (rule 5)
      - [simmer, "S:5分"]          # 煮つめる; the thickened clause is a state clause
    dropped: [not-procedure]
  - n: 6
    tasks:
      - [transfer, "U:器", "F:さば|さば（切り身）"]
      - [serve, "F:長ねぎ"]
      - [pour, "F:煮汁"]
    dropped: [comment]             # credit line (rule 16)
