# Gold for d07-tuna-chijimi.json (webstyle13, writer d: 防災 / 非常食 pages; written and annotated blind from the spec;
# CC0-1.0). JSON-LD whose top level is an array of two nodes (Organization, Recipe); the Recipe node is the recipe;
# HowToSteps `text`; group mark ☆ in recipeIngredient.
id: d07-tuna-chijimi
recipe: d07-tuna-chijimi.json
steps:
  - n: 1
    tasks:
      - [cut, "F:青ねぎ", "T:キッチンばさみ"]   # ? kitchen scissors typed T; 3cm長さ: a size
    dropped: [comment]
  - n: 2
    tasks:
      - [add, "U:ポリ袋", "F:薄力粉", "F:片栗粉", "A:水"]
      - [knead, "U:袋", "S:よく"]     # ? 揉み混ぜる (webstyle12 NOTES 12); 袋の上から
  - n: 3
    tasks:
      - [drain, "F:コーン|ホールコーン缶"]   # 汁気を切る
      - [add, "F:ツナ|ツナ缶|ツナ缶（油漬け）", "F:コーン|ホールコーン缶", "F:青ねぎ", "U:袋"]   # ? 缶汁ごと: not coded; 一緒に: not S
      - [knead]                       # さらに: not S
  - n: 4
    tasks:
      - [add, "E:フライパン", "A:ごま油"]   # 半量: a quantity
      - [heat, "E:カセットコンロ", "C:medium"]
  - n: 5
    tasks:
      - [cut, "T:はさみ", "U:袋"]     # ? 袋の角を切る: the bag coded
      - [pour, "F:生地", "E:フライパン"]   # ? 絞り出す: the first verb's row is drain, but the sense is plainly pouring out (NOTES 10)
      - [transfer]                    # ? 広げる as written (webstyle12 NOTES 13); 丸く: a shape
  - n: 6
    tasks:
      - [bake, "S:4分"]               # こんがりしたら: a state; ほど: not coded
      - [flip, "T:フライ返し"]
  - n: 7
    tasks:
      - [pour, "A:ごま油", "E:鍋肌"]  # ? 鍋肌 typed E; 残りの: not S
      - [bake, "T:ヘラ", "S:3分"]     # ? 押さえる has no row: its tool attaches to the next task (rule 5)
  - n: 8
    tasks:
      - [mix, "A:醤油", "A:酢"]       # ☆ stands for its members; 作る has no row
      - [bake, "F:チヂミ"]            # ? 焼き上がった: a relative clause of an operation not just instructed (rule 13, webstyle12 NOTES 17)
      - [cut, "T:キッチンばさみ", "F:チヂミ"]   # 切り分ける (rule 4)
      - [serve, "F:たれ"]             # 添える; the recipe's own たれ is F
  - n: 9
    excluded: comment                 # ※ safety lines
