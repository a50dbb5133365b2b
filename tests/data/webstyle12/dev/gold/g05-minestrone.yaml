# Gold for g05-minestrone.json (webstyle12, writer g: an AI chatbot's answer posted on a recipe site; written and
# annotated blind from the spec; CC0-1.0). JSON-LD whose recipeInstructions is ONE string: its lines, each opened by
# `1.` …, are the steps (NOTES 1); a `nutrition` object.
id: g05-minestrone
recipe: g05-minestrone.json
steps:
  - n: 1
    tasks:
      - [cut, "F:野菜"]               # ? the bracketed list of vegetables gives no codes (rule 1 read for every bracket); 1cm角: a size; すべて not S
      - [marinate, "F:じゃがいも", "A:水"]   # さらしておきましょう: the step's instruction
  - n: 2
    tasks:
      - [cut, "F:にんにく"]           # a parallel construction with the verb elided (rule 4): one task per food
      - [cut, "F:ベーコン"]
  - n: 3
    tasks:
      - [add, "E:鍋", "A:オリーブオイル", "F:にんにく"]
      - [heat, "C:low", "S:じっくり"] # ? 弱火にかけ、…じっくり加熱する: two heat verbs for one act, one task (webstyle11 NOTES 17); 香りが立つまで: a state
    dropped: [comment]                # ⚠️ a warning
  - n: 4
    tasks:
      - [add, "F:ベーコン", "F:玉ねぎ", "F:にんじん", "F:セロリ"]
      - [stir_fry, "C:medium", "S:5分"]
  - n: 5
    tasks:
      - [add, "F:じゃがいも", "F:キャベツ", "F:トマト缶|カットトマト缶", "A:水", "A:コンソメ|コンソメ（固形）"]   # canned food typed F (section 1)
      - [boil]                        # 煮立たせる
  - n: 6
    tasks:
      - [skim]                        # アクを取る; 沸騰したら restates the boil just instructed (rule 13)
      - [heat, "C:low"]
      - [cover]                       # ? 蓋をずらしてのせる (a lid set ajar) read as 蓋をする (rule 15), not transfer
      - [simmer, "S:15〜20分"]        # 煮込む
  - n: 7
    tasks:
      - [season, "A:塩・こしょう"]
      - [transfer, "U:器"]
      - [sprinkle, "F:パセリ|パセリ（みじん切り）"]   # 散らす
    dropped: [comment]                # お好みで…かけてもおいしい (section 2's comment example)
  - n: 8
    excluded: comment                 # a substitution note; the closing line
