# Gold for b11-minestrone.json (written for this project, CC0-1.0).
# schema.org Recipe inside an @graph; each HowToStep is one step, numbered from 1.
id: b11-minestrone
recipe: b11-minestrone.json
steps:
  - n: 1
    tasks:
      - [cut, "F:ベーコン"]
      - [cut, "F:玉ねぎ", "F:にんじん", "F:セロリ", "F:じゃがいも"]  # 1cm角 is a cut size, not S
      - [wash, "F:じゃがいも", "S:さっと"]  # noun+する 水洗いする
      - [cut, "F:キャベツ"]
      - [cut, "F:にんにく", "F:パセリ"]
    dropped: [not-procedure]
  - n: 2
    tasks:
      - [add, "E:鍋", "A:オリーブオイル", "F:にんにく"]
      - [heat, "C:low"]
      - [add, "F:ベーコン"]
      - [stir_fry]
    dropped: [not-procedure]
  - n: 3
    tasks:
      - [add, "F:玉ねぎ", "F:にんじん", "F:セロリ"]
      - [stir_fry, "C:medium"]
      - [add, "F:じゃがいも", "F:キャベツ"]  # しんなりしたら is a state clause
      - [stir_fry]  # 油が全体に回るまで is a state clause: its food is not coded
    dropped: [not-procedure, comment]
  - n: 4
    tasks:
      - [add, "F:トマト缶|カットトマト缶", "A:水", "A:コンソメ|顆粒コンソメ"]  # canned food is F
      - [mix]
      - [boil]
      - [skim]
      - [cover]
      - [simmer, "C:low", "S:15分"]
    dropped: [not-procedure, conditional]
  - n: 5
    tasks:
      - [season, "A:塩", "A:こしょう"]
      - [transfer, "U:器"]
      - [sprinkle, "F:粉チーズ", "F:パセリ"]
    dropped: [not-procedure]
  - n: 6
    tasks:
      - [rest]  # 冷めたら (rule 14, no subject written)
      - [add, "U:保存容器"]
      # 冷蔵庫で保存して…食べきる: no verb of the table, and no later task in the sentence for 冷蔵庫 to attach to
    dropped: [not-procedure, conditional]  # ? 温め直すときは (when reheating) is an optional action: conditional
