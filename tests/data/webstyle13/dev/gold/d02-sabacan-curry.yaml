# Gold for d02-sabacan-curry.json (webstyle13, writer d: 防災 / 非常食 pages; written and annotated blind from the spec;
# CC0-1.0). JSON-LD, recipeInstructions HowToSteps with `name` only and no `text`: the name is the step's text here
# (NOTES 2).
id: d02-sabacan-curry
recipe: d02-sabacan-curry.json
steps:
  - n: 1
    tasks:
      - [peel, "F:玉ねぎ"]            # 皮をむいて
      - [cut]                         # 薄切りにし
      - [peel, "F:じゃがいも", "F:にんじん"]   # ? one clause, two foods: one task (webstyle12 NOTES 18)
      - [cut]                         # 1cm角: a size
    dropped: [comment]                # ? a ※ note of advice worded as an instruction (rule 8)
  - n: 2
    tasks:
      - [add, "E:鍋", "A:サラダ油"]
      - [heat, "E:カセットコンロ", "C:medium"]   # カセットコンロの中火で熱し
      - [stir_fry, "F:玉ねぎ", "S:2分"]
  - n: 3
    tasks:
      - [add, "F:じゃがいも", "F:にんじん", "F:サバ|サバ水煮缶"]   # ? 缶汁ごと: not coded (NOTES 16)
    dropped: [comment]
  - n: 4
    tasks:
      - [pour, "F:野菜ジュース|野菜ジュース（食塩無添加）"]   # a juice is F (section 1)
      - [boil]                        # 煮立ったら (rule 3)
      - [cover]
      - [simmer, "C:low", "S:10分"]
    dropped: [comment]
  - n: 5
    tasks:
      - [heat_off]                    # いったん: not S
      - [crack, "A:カレールウ"]       # ? 割り入れる is crack by rule 4, here of a roux block; roux is A (section 1)
      - [dissolve]
  - n: 6
    tasks:
      - [heat, "C:low"]               # 弱火にかけ; 再び: not S
      - [mix, "S:時々"]               # 混ぜながら (rule 2)
      - [simmer, "S:5分"]             # とろみがつくまで: a state
  - n: 7
    tasks:
      - [transfer, "U:器"]
    dropped: [comment]
  - n: 8
    excluded: comment                 # ※ ローリングストック advice
