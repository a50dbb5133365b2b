# Gold for c12-gyunyupurin.txt (batch A, written and annotated blind from the spec; CC0-1.0).
id: c12-gyunyupurin
recipe: c12-gyunyupurin.txt
steps:
  - n: 1
    tasks:
      - [add, "U:器", "A:水"]
      - [sprinkle, "F:粉ゼラチン|ゼラチン"]  # sprinkle-in compound (rule 4); gelatine is a food (F), see NOTES
      # soften verb not in the table: no task; its duration has no later task in the sentence and is lost
    dropped: [comment]  # ※ note
  - n: 2
    tasks:
      - [add, "E:鍋", "F:牛乳", "A:砂糖"]
      - [heat, "C:medium"]  # weaker-medium heat is medium
      - [mix]
      - [dissolve, "A:砂糖"]
      - [heat_off]  # the just-before-boiling noun is not a boil verb
  - n: 3
    tasks:
      - [add, "F:@1"]
      - [mix, "T:ゴムベラ|ヘラ", "S:静かに"]
      - [dissolve, "S:完全に"]
      - [add, "A:バニラエッセンス"]
      - [mix]
  - n: 4
    tasks:
      - [drain, "T:茶こし"]  # strain verb (漉す) is drain; a tea strainer is a hand tool, see NOTES
      - [pour, "U:容器"]
      - [rest]
    dropped: [comment]
  - n: 5
    tasks:
      - [cover, "U:ラップ"]
      - [rest, "E:冷蔵庫", "S:3時間以上|3時間"]  # chill-and-set compound takes the first verb (rule 4); fridge as E, see NOTES
  - n: 6
    tasks:
      - [wash, "F:いちご"]  # ? wash + do, taken as the listed wash verb (rule 15)
      - [trim]  # the hull is not coded
      - [cut]
      - [serve, "F:プリン", "F:いちご", "F:ミント|ミントの葉"]  # the set-pudding relative clause: set verb not in the table, no task; the pudding is a destination food (rule 5)
    dropped: [comment, comment]
