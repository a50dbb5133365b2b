# Gold for m05-carbonara.html (webstyle4, writer m: recipe media; written and annotated blind from the spec; CC0-1.0).
# An HTML page with a schema.org Recipe in JSON-LD: one step per HowToStep, numbered from 1 in order; the letter
# mark "A " in recipeIngredient strings is the group A (NOTES 1). The page body is not annotated.
id: m05-carbonara
recipe: m05-carbonara.html
steps:
  - n: 1
    tasks:
      - [cut, "F:ベーコン"]    # 棒状 is a shape, not S
      - [crush, "F:にんにく", "T:包丁|包丁の腹"]  # ? the flat of the knife is the knife as the tool
  - n: 2
    tasks:
      - [add, "U:ボウル|ボール", "F:卵", "F:卵黄", "F:粉チーズ", "F:生クリーム"]   # group A
      - [mix, "T:泡立て器", "S:よく"]
  - n: 3
    tasks:
      - [boil, "E:鍋", "A:湯"]
      - [add, "A:塩"]
      - [parboil, "F:スパゲッティ"]   # start-to-boil compound: the first verb (rule 4)
  - n: 4
    tasks:
      - [add, "E:フライパン", "A:オリーブオイル", "F:にんにく"]
      - [heat, "C:low"]
      # aroma clause: state
      - [add, "F:ベーコン"]
      - [stir_fry]             # the until-crisp clause is a state clause
  - n: 5
    tasks:
      - [parboil, "F:スパゲッティ"]   # ? intransitive temporal clause after another operation: a task with its subject (rules 13, 14)
      - [drain]                # what it removes (湯) is not coded (rule 6)
      - [add, "E:フライパン", "F:@4"]   # a container named with a reference: its own code plus F:@4 (rule 10)
      - [add, "F:ゆで汁"]      # the recipe's own cooking water, like 煮汁: F
      - [mix, "S:さっと"]
      - [heat_off]
  - n: 6
    tasks:
      - [pour, "F:@2"]
      - [mix, "S:手早く"]      # 余熱で names no heat level; the until clause is a state clause
    dropped: [comment]         # POINT remark
  - n: 7
    tasks:
      - [transfer, "U:器"]
      - [sprinkle, "A:黒こしょう|粗びき黒こしょう"]
