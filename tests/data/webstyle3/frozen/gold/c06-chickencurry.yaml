# Gold for c06-chickencurry.txt (batch A, written and annotated blind from the spec; CC0-1.0).
id: c06-chickencurry
recipe: c06-chickencurry.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:玉ねぎ"]
      - [cut, "F:にんじん", "F:じゃがいも"]  # parallel construction with an elided verb: one task per topic (rule 4)
      - [cut, "F:にんにく", "F:しょうが"]
  - n: 2
    tasks:
      - [wipe, "F:鶏肉|鶏もも肉", "T:キッチンペーパー"]
      - [cut]
  - n: 3
    tasks:
      - [add, "E:鍋", "A:サラダ油"]
      - [heat, "C:low"]  # low-heat + put-on-the-heat: heat with C:low
      - [stir_fry, "F:にんにく", "F:しょうが"]
      # aroma clause: state (rule 2b)
      - [add, "F:玉ねぎ"]
      - [stir_fry, "C:medium", "S:じっくり"]  # the bracketed duration is an aside: no codes (rule 1)
    dropped: [comment]  # ※ advice
  - n: 4
    tasks:
      - [add, "F:鶏肉|鶏もも肉"]
      - [stir_fry]  # surface-colour until-clause is a state
      - [add, "F:にんじん", "F:じゃがいも"]
      - [stir_fry, "S:さっと"]
  - n: 5
    tasks:
      - [pour, "A:水"]
      - [heat, "C:high"]
      - [boil]
      - [skim]  # scoop-off compound: the scoop verb has no operation, so the listed skim idiom (rule 4)
      - [cover]
      - [simmer, "C:low", "S:20分", "S:コトコト"]
  - n: 6
    tasks:
      - [heat_off]
      - [crack, "A:ルウ|カレールウ"]  # break-in compound takes the first verb (rule 4)
      - [dissolve]
      - [grate, "F:りんご"]
      - [add]  # its food was coded on the grate task
      - [add, "F:ヨーグルト|プレーンヨーグルト"]
      - [mix]
  - n: 7
    tasks:
      - [heat, "C:low"]
      - [mix, "S:時々"]  # mix-while, then simmer (rule 2); thickening clause is a state
      - [simmer, "S:10分"]
  - n: 8
    tasks:
      - [transfer, "F:ご飯", "U:器"]
    dropped: [conditional, comment]  # only action optional (rule 8); remark
  - n: 9
    excluded: reference  # one sentence (♪ does not end a sentence): a pointer to another recipe with a link (rule 16)
