# Gold for d06-minestrone.txt (batch B, written and annotated blind from the spec by helper H8; CC0-1.0).
# Steps carry no numbers: numbered from 1, one a line.
id: d06-minestrone
recipe: d06-minestrone.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:野菜"]
      - [marinate, "F:じゃがいも", "A:水"]
      - [drain]
      - [cut, "F:ベーコン"]
      - [cut, "F:にんにく"]
    dropped: [not-procedure]   # 準備 heading
  - n: 2
    tasks:
      - [add, "E:鍋", "A:オリーブオイル", "F:にんにく"]
      - [heat, "C:low"]
      - [add, "F:ベーコン", "F:玉ねぎ", "F:にんじん", "F:セロリ"]   # the in-this-order phrase is a sequence word, not S
      - [stir_fry, "C:medium", "S:5分"]
    dropped: [not-procedure]
  - n: 3
    tasks:
      - [add, "F:キャベツ", "F:じゃがいも"]
      - [stir_fry, "S:さっと"]
      - [add, "F:トマト缶|ホールトマト缶"]
      - [crush, "T:木べら", "F:トマト|ホールトマト缶", "S:粗く"]   # degree of a crush (as puripuri-1 step 1)
      - [add, "A:水", "A:コンソメ|顆粒コンソメ", "A:ローリエ"]
      - [boil]
      - [skim]
    dropped: [not-procedure]   # heading that is itself an operation verb: still a heading (rule 9)
  - n: 4
    tasks:
      - [cover]
      - [simmer, "C:low", "S:15分"]
      - [season, "A:塩", "A:こしょう"]
  - n: 5
    tasks:
      - [transfer, "T:お玉", "U:器"]
      - [sprinkle, "F:粉チーズ"]   # optional clause kept: the sentence has another action
