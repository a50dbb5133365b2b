# Gold for n03-chicken-curry.txt (webstyle5, writer n: food blogger; written and annotated blind from the spec; CC0-1.0).
# Steps are blocks separated by blank lines; each line of a block ends a sentence.
id: n03-chicken-curry
recipe: n03-chicken-curry.txt
steps:
  - n: 1
    tasks:
      - [trim, "F:鶏もも肉|鶏肉"]  # 脂を取り除く; the part is not coded (NOTES 11)
      - [cut]                      # 大きめの一口大: size, not S
      - [sprinkle, "A:塩", "A:こしょう"]
      - [add, "U:ポリ袋|袋"]       # ? a plastic bag used as a container typed U (NOTES 14)
      - [add, "F:プレーンヨーグルト|ヨーグルト", "A:カレー粉"]   # group ★; curry powder is A (section 1)
      - [knead, "S:よく"]          # ? 袋の上から only locates (NOTES 11)
      - [rest, "E:冷蔵庫", "S:30分"]   # 置く with a duration (rule 11); the bracketed alternative gives no codes
    dropped: [comment]
  - n: 2
    tasks:
      - [cut, "F:玉ねぎ"]
      - [cut]
      - [peel, "F:にんじん", "F:じゃがいも"]
      - [cut]
      - [marinate, "F:じゃがいも", "A:水"]   # さらす
      - [grate, "F:にんにく", "F:しょうが"]
  - n: 3
    tasks:
      - [add, "E:鍋|厚手の鍋", "A:サラダ油", "A:バター"]   # 厚手 is no code
      - [heat, "C:medium"]
      - [dissolve, "A:バター"]     # intransitive temporal clause of a listed operation (rule 14)
      - [add, "F:玉ねぎ"]
      - [stir_fry]
      # softened clause: state
      - [heat, "C:medium"]         # 弱めの中火にする
      - [stir_fry, "T:木べら|ヘラ", "S:20分", "S:じっくり"]   # ? scraping (こそげる) is no operation here: its tool attaches to the next task (rule 5); 鍋底 only locates
    dropped: [conditional]         # ? 〜そうになったら…足すと…: an action hanging on a judgement, worded as a tip (NOTES 6)
  - n: 4
    tasks:
      # turns-amber clause: state
      - [add, "F:にんにく", "F:しょうが"]
      - [stir_fry, "S:1分"]
      - [add, "F:@1|鶏肉|鶏もも肉"]   # 〜ごと adds no second object (NOTES 15)
      - [stir_fry]                 # until-colour-change: state
  - n: 5
    tasks:
      - [drain, "F:じゃがいも"]    # relative clause 水気を切ったじゃがいも (rule 12); it comes first in the text
      - [add, "F:にんじん", "F:じゃがいも"]
      - [stir_fry, "S:さっと"]
      - [pour, "A:水"]
      - [heat, "C:high"]
      - [boil]
      - [skim]
      - [cover]
      - [simmer, "C:low", "S:15分"]
  - n: 6
    tasks:
      - [heat_off]                 # いったん: sequence word
      - [crack, "A:カレールウ|ルウ"]   # ? 割り入れる is crack by rule 4, even for breaking roux blocks into the pot; roux is A (section 1)
      - [mix, "T:お玉"]
      - [dissolve, "S:よく"]
    dropped: [comment]             # the reason remark (〜ので…守ってくださいね)
  - n: 7
    tasks:
      - [add, "A:ウスターソース", "A:ケチャップ", "A:はちみつ", "F:板チョコレート|チョコレート"]   # group 【隠し味】 by its name; honey is A
      - [heat, "C:low"]            # 再び: sequence word
      - [mix, "S:ときどき"]        # 底から only locates
      - [simmer, "S:10分"]
    dropped: [conditional]         # 〜ようなら…煮詰めてください
  - n: 8
    tasks:
      - [transfer, "U:器", "F:ごはん|温かいごはん"]
      - [pour, "F:カレー"]         # the dish itself, an intermediate product
    dropped: [comment]
