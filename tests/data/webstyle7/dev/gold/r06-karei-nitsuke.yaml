# Gold for r06-karei-nitsuke.txt (webstyle7, writer r: a restaurant chef's column; written and annotated blind from
# the spec; CC0-1.0). Steps are blocks numbered 「1.」; full-width digits in the text (S codes half-width, rule 7);
# simmered fish (煮切る, 落としぶた).
id: r06-karei-nitsuke
recipe: r06-karei-nitsuke.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:かれい|かれい（切り身）"]   # 切り目を入れる (webstyle6 NOTES 9a); 皮目 is a part
      - [transfer, "U:ざる|ザル"]   # 並べる
      - [pour, "A:熱湯|湯"]         # かける
      - [transfer, "A:冷水|水"]     # 冷水に取る; すぐに: not S
      - [wash]                      # ぬめり: what is removed, not coded
  - n: 2
    tasks:
      - [wash, "F:ごぼう", "T:たわし"]   # こすり洗い (webstyle6 NOTES 9)
      - [cut]
      - [cut]                       # ? 縦半分に割る: splitting with the knife, read as 切る (NOTES 9a), not crack
      - [cut, "F:しょうが"]
  - n: 3
    tasks:
      - [add, "E:鍋", "A:酒", "A:みりん"]   # group ★; 浅めの: no code
      - [heat, "C:medium"]
      - [boil]                      # 煮立ったら
      - [boil, "S:30秒"]            # ? 煮切る (boil off the alcohol) read as (アルコールを) 飛ばす (rule 15)
  - n: 4
    tasks:
      - [add, "A:水", "A:砂糖", "A:しょうゆ"]
      - [boil]                      # 再び煮立てる
      - [transfer, "F:かれい|かれい（切り身）"]   # 並べ入れる (rule 4); 重ならないように: negated
  - n: 5
    tasks:
      - [add, "F:ごぼう", "F:しょうが"]   # 空いたところ: a place
      - [pour, "F:煮汁", "T:お玉", "F:魚|かれい"]   # ? 魚に: a food as destination (rule 5)
  - n: 6
    tasks:
      - [cover, "U:アルミホイル"]   # a sheet that covers is U (section 1); 落としぶたをする as 蓋をする
      - [simmer, "C:medium", "S:10分"]
    dropped: [comment]              # 〜のが目安です; 煮すぎると is hypothetical
  - n: 7
    tasks:
      - [cover]                     # 落としぶたを外す as 蓋を取る (webstyle6 NOTES 9a)
      - [pour, "F:煮汁", "T:スプーン", "F:魚|かれい"]   # かけながら
      - [simmer, "S:2分"]           # 煮からめる
  - n: 8
    tasks:
      - [transfer, "U:器", "F:かれい", "F:ごぼう"]
      - [pour, "F:煮汁"]
      - [serve, "F:しょうが"]
