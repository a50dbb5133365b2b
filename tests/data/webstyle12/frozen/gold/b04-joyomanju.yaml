# Gold for b04-joyomanju.txt (webstyle12, writer b: a bread and 和菓子 class handout; written and annotated blind from
# the spec; CC0-1.0). Recipe data, steps `1.`; steamed buns in a 蒸し器 with a せいろ; ※ notes.
id: b04-joyomanju
recipe: b04-joyomanju.txt
steps:
  - n: 1
    tasks:
      - [shape, "F:こしあん"]         # 分ける has no row (webstyle11 NOTES 16); 丸める; 25gずつ: a quantity
      - [cover, "U:ラップ"]           # ラップをかけておく; 乾かないように: a negated purpose
  - n: 2
    tasks:
      - [grate, "F:大和芋|大和芋（皮をむいたもの）", "T:おろし金"]   # ? おろし金 typed T
      - [add, "U:すり鉢"]
      - [crush, "T:すりこ木", "S:よく"]   # ? 擂る read as crush (t01 2); 粘りが出るまで: a state
  - n: 3
    tasks:
      - [add, "A:上白糖", "S:3回"]    # 分ける has no row, its count attaches to the add (webstyle11 h06 3)
      - [mix, "T:すりこ木", "S:よく"] # そのつど not S
    dropped: [comment]                # ※ a guide
  - n: 4
    tasks:
      - [transfer, "U:こね台", "F:上用粉"]   # ? 広げる (things); こね台 typed U (b01 3)
      - [transfer, "F:@3"]            # 3をのせる (rule 10)
      - [knead, "S:少しずつ"]         # ? 取り込む has no row: its S word attaches to the next task (rule 5); 練る; 耳たぶくらいの固さになるまで: a state
  - n: 5
    tasks:
      - [shape, "F:生地"]             # のばす; 棒状に: a shape
      - [cut, "T:スケッパー"]         # ? 10等分する (b01 7)
  - n: 6
    tasks:
      - [transfer, "F:生地"]          # ? 広げる of dough in the palm: the listed row as written (webstyle11 NOTES 15; b03 5); 手に手粉をつける: つける has no row
      - [transfer, "F:あん|こしあん"] # のせる
      - [wrap]                        # 包む
      - [shape]                       # 形を整える; とじ目を下にして: no code
  - n: 7
    tasks:
      - [boil, "E:蒸し器", "A:湯"]    # ? 沸かす; 蒸し器 typed E (g07 4)
      - [transfer, "U:クッキングシート", "U:せいろ"]   # ? クッキングシートを敷いたせいろ: a relative clause (rule 12); 蒸気が上がったら: a state; せいろ typed U
      - [transfer, "U:せいろ", "F:饅頭"]   # 並べる; 間隔をあけて: no code
  - n: 8
    tasks:
      - [pour, "T:霧吹き", "A:水"]    # ? 霧吹きで水をかける: かける (pour) with a sprayer typed T
      - [wrap, "U:布巾"]              # ? 布巾で包んだ蓋: a relative clause (rule 12); a cloth wrapping typed U (section 1)
      - [cover]                       # 蓋をする
      - [steam, "C:high", "S:10分"]
  - n: 9
    tasks:
      - [rest, "T:うちわ"]            # ? あおぐ has no row: its tool attaches to the cooling (rule 5); 蒸し上がったら restates the steam (rule 13); つやを出す has no row
  - n: 10
    excluded: conditional             # ※ 〜場合は
