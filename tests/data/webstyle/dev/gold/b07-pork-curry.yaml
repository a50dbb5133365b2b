# Gold for b07-pork-curry.txt (written for this project, CC0-1.0). Blank-line separated step blocks.
id: b07-pork-curry
recipe: b07-pork-curry.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:玉ねぎ"]
      - [cut]  # 繊維を断つように is a manner clause with a verb not in the table
      - [peel, "F:にんじん", "T:ピーラー"]
      - [cut]
      - [peel, "F:じゃがいも"]
      - [cut]
      - [marinate, "A:水", "S:5分"]
      - [cut, "F:にんにく"]
    dropped: [not-procedure, comment, comment, comment]  # heading; three chef's explanations
  - n: 2
    tasks:
      - [cut, "F:豚肉|豚肩ロース角切り肉"]  # ? 大きければ is a conditional clause inside a sentence with other actions: kept (rule 8)
      - [sprinkle, "A:塩", "A:こしょう"]
      - [knead, "S:軽く"]
    dropped: [not-procedure, comment]
  - n: 3
    tasks:
      - [heat, "E:鍋", "A:サラダ油", "C:medium"]  # 厚手の describes the pot
      - [add, "F:にんにく"]
      - [stir_fry, "C:low"]
      - [add, "F:玉ねぎ"]
      - [heat, "C:medium"]
      - [mix, "T:木べら", "S:時々"]
      - [stir_fry, "S:15分", "S:じっくり"]  # 約15分: the approximation mark is not part of the S code
    dropped: [not-procedure, comment, comment, comment]  # the microwave time-saving tip (〜と短縮できます); the POINT note: 〜と失敗しません, 〜のがコツです
  - n: 4
    tasks:
      - [transfer, "F:玉ねぎ", "E:鍋"]  # 寄せる (push aside in the pot) is a listed transfer
      - [add, "A:サラダ油"]
      - [add, "F:豚肉|豚肩ロース角切り肉"]
      - [bake]  # ? compound 焼きつける: first verb 焼く (rule 4); 色が変わるまで is a state clause
      - [drain, "F:じゃがいも"]  # relative clause 水気を切った gives a task and codes its head noun (rule 12)
      - [add, "F:にんじん", "F:じゃがいも"]
      - [stir_fry]
    dropped: [not-procedure, comment]  # ? the repeated step number 「4.」 belongs to the heading sentence and gives no code
  - n: 5
    tasks:
      - [add, "A:水", "A:ローリエ"]
      - [heat, "C:high"]
      - [boil]
      - [skim, "S:ていねいに"]  # ? compound すくい取る: すくう has no operation, so the listed アクを取る (skim); アク not coded
      - [heat, "C:medium"]  # 弱めの中火 is medium
      - [cover]
      - [simmer, "S:15分"]  # 15分程
      - [cover, "S:時々"]  # 蓋を取る is a listed cover
      - [mix]
      - [simmer, "F:じゃがいも"]  # intransitive 煮えたら after a mix (not a restatement): a task coding its subject (rules 13, 14)
      - [transfer, "A:ローリエ"]
      - [heat_off]
    dropped: [not-procedure, comment, conditional]  # ※ doneness test; 〜ていたら
  - n: 6
    tasks:
      - [crack, "A:ルウ|カレールウ"]  # ? 割り入れる is crack by rule 4, even for roux
      - [mix]
      - [dissolve, "A:ルウ|カレールウ"]  # ルウが溶けたら (rule 14)
      - [heat, "C:low"]  # 再び is a sequence word
      - [mix]  # 焦げつかないように is a purpose clause
      - [simmer, "S:5分"]
    dropped: [not-procedure, comment, comment]
  - n: 7
    tasks:
      - [add, "A:トマトケチャップ", "A:はちみつ"]  # 隠し味の材料: the 【隠し味】 group
      - [mix]  # ひと混ぜする (noun+する of 混ぜる)
      - [heat_off]
      - [cover]
      - [rest, "S:10分"]  # そのまま is not S
    dropped: [not-procedure, comment]
  - n: 8
    tasks:
      - [season, "A:塩", "A:こしょう"]  # 味をみて (tasting) gives no task
      - [transfer, "U:器", "F:ご飯"]
      - [pour, "F:カレー"]  # ? the dish itself, an intermediate product (F); not in the list
      - [serve, "F:福神漬け"]  # お好みで clause inside a sentence with other actions: kept
    dropped: [not-procedure, reference, conditional, comment]  # ? the last sentence continues the 〜場合は alternative but is worded as 〜のがポイントです: comment
  - n: 9
    tasks:
      - [rest, "F:カレー"]  # 粗熱が取れたら (rule 3); the topic カレー is its subject
      - [transfer, "U:保存容器"]
      - [add, "E:冷蔵庫"]  # ? the refrigerator typed E (a large appliance that stays in place)
    dropped: [not-procedure, comment, conditional, comment]  # storage note; 〜場合は; the 〜より転載 credit (rule 16)
