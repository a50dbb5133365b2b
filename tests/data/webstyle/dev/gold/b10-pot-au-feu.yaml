# Gold for b10-pot-au-feu.txt (written for this project, CC0-1.0).
# Steps are blank-line separated blocks with no numbers, each opening with a one-word heading: numbered from 1.
id: b10-pot-au-feu
recipe: b10-pot-au-feu.txt
steps:
  - n: 1
    tasks:
      - [peel, "F:じゃがいも"]
      - [cut]
      - [marinate, "A:水"]
      - [peel, "F:にんじん"]
      - [cut]
      - [cut]  # 太い部分 (a part, not a food word) names no code
      - [cut, "F:玉ねぎ"]  # 根元を残して: verb not in the table, its part not coded
      - [cut, "F:キャベツ"]
      - [trim, "F:セロリ", "T:ピーラー"]  # the removed 筋 is not coded
      - [cut]
      - [cut, "F:ソーセージ|ウインナーソーセージ"]
    dropped: [not-procedure]  # ? the one-word heading 準備 is its own sentence (rule 9)
  - n: 2
    tasks:
      - [add, "E:鍋", "A:水", "A:コンソメ|固形コンソメ", "A:ローリエ"]
      - [heat]  # 火にかける
      - [dissolve, "A:コンソメ|固形コンソメ"]  # コンソメが溶けたら (rule 14)
      - [add, "F:じゃがいも", "F:にんじん", "F:玉ねぎ", "F:セロリ"]
      - [boil]
      - [skim]
      - [cover]
      - [simmer, "C:low", "S:コトコト", "S:20分"]
    dropped: [not-procedure, comment]
  - n: 3
    tasks:
      - [add, "F:キャベツ", "F:ソーセージ|ウインナーソーセージ"]
      - [simmer, "S:10分"]
      - [season, "A:塩", "A:こしょう"]  # くたっとしたら is a state clause; 塩・こしょう is two list items
      - [transfer, "U:器", "F:具材"]  # ? compound 盛り合わせる: first verb 盛る; 具材 (the cooked solids) coded as an F intermediate
      - [pour, "F:スープ"]  # ? the recipe's own broth, coded F like 煮汁 (not a bought stock)
      - [serve, "A:粒マスタード"]  # ? mustard typed A (a condiment); 適宜 in the list but no お好みで in the step
    dropped: [not-procedure, comment]  # serving suggestion 〜てもおいしいです
