# Gold for a09-beef-stew.txt (written for this project, CC0-1.0; annotated blind from the spec).
id: a09-beef-stew
recipe: a09-beef-stew.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:牛肉|牛すね肉"]  # the bracketed size is an aside: no codes
      - [sprinkle, "A:塩", "A:こしょう", "S:しっかり"]
      - [sprinkle, "F:小麦粉", "S:薄く"]  # degree of a coating, not a cut shape
    dropped: [not-procedure, comment, comment, comment]  # heading fused with no separator; quote; two remarks on the meat
  - n: 2
    tasks:
      - [cut, "F:玉ねぎ"]
      - [cut, "F:にんじん"]
      - [peel, "F:じゃがいも"]
      - [cut]
      - [marinate, "F:じゃがいも", "A:水"]  # ? let's-do form given at the time of the action is an instruction, not after-the-fact advice (rule 8)
      - [trim, "F:マッシュルーム"]
      - [cut]
      - [cut, "F:にんにく"]
    dropped: [not-procedure]
  - n: 3
    tasks:
      - [add, "E:鍋", "A:サラダ油"]
      - [heat, "C:medium"]
      - [transfer, "F:牛肉|牛すね肉"]
      - [bake, "S:こんがり"]  # the on-all-sides word is extent, not S
      # the baked clause of the last sentence restates the bake: no task
      - [transfer]
    dropped: [not-procedure, comment, comment]
  - n: 4
    tasks:
      - [add, "E:鍋", "A:バター", "F:にんにく"]
      - [stir_fry, "C:low"]
      - [add, "F:玉ねぎ"]  # the aroma clause is a state
      - [stir_fry, "C:medium", "S:15分", "S:じっくり"]
    dropped: [not-procedure, comment, conditional, comment, comment]  # the it-is-the-point sentence is advice (comment)
  - n: 5
    tasks:
      - [add, "F:@3|牛肉", "E:鍋"]
      - [pour, "A:赤ワイン"]
      - [heat, "C:high"]
      - [boil]  # ? the fly-off-the-alcohol verb is listed under boil; the alcohol is what is driven off, not coded
      - [add, "A:水", "A:ローリエ"]  # dried bay leaf: a dried herb, A
      - [boil]
      - [skim, "S:丁寧に"]
      - [cover]
      - [simmer, "C:low", "S:1時間半", "S:コトコト"]
    dropped: [not-procedure, conditional, comment, comment, reference]
  - n: 6
    tasks:
      - [drain, "F:じゃがいも"]  # relative clause comes before the main verb in the text
      - [add, "F:にんじん", "F:じゃがいも"]
      - [simmer, "S:20分"]
      - [add, "F:マッシュルーム"]  # the vegetables-soft clause is a state
      - [simmer, "S:5分"]
    dropped: [not-procedure]  # heading after a full-width space
  - n: 7
    tasks:
      - [heat_off]
      - [crack, "A:ルウ|ビーフシチューのルウ"]  # ? break-in compound is crack by rule 4, even for roux blocks
      - [dissolve, "S:よく"]
      # the melted clause restates the dissolve: no task
      - [heat, "C:low"]
      - [mix, "S:時々"]
      - [simmer, "S:10分"]
      - [season, "A:塩", "A:こしょう"]  # tasting gives no task (rule 8)
    dropped: [not-procedure, comment, comment]
  - n: 8
    tasks:
      - [transfer, "U:器"]
      - [pour, "F:生クリーム", "A:乾燥パセリ"]  # optional clause inside a sentence with another action is kept (rule 8); group ◎ expanded
    dropped: [not-procedure, comment, comment, reference, comment]
