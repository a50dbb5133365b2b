# Gold for m06-gyudon.json (webstyle4, writer m: recipe media; written and annotated blind from the spec; CC0-1.0).
# A schema.org Recipe as JSON-LD: one step per HowToStep, numbered from 1 in order; the leading ◆ of
# recipeIngredient strings is the group ◆ (NOTES 1).
id: m06-gyudon
recipe: m06-gyudon.json
steps:
  - n: 1
    tasks:
      - [cut, "F:玉ねぎ"]
      - [cut, "F:しょうが"]
  - n: 2
    tasks:
      - [add, "E:鍋", "A:だし汁", "A:しょうゆ", "A:みりん", "A:酒", "A:砂糖"]   # group ◆
      - [heat, "C:medium"]
      - [boil]
      - [add, "F:玉ねぎ", "F:しょうが"]
      - [simmer, "S:5分"]
  - n: 3
    tasks:
      - [mix, "F:牛肉|牛こま切れ肉"]   # the loosen verb is listed under mix; 〜ながら gives its own task (rule 2)
      - [add]
      - [skim]
      - [simmer, "C:low", "S:5分"]
    dropped: [comment]   # ※ advice
  - n: 4
    tasks:
      - [heat_off]
      - [cover]
      - [rest, "S:10分"]
  - n: 5
    tasks:
      - [transfer, "U:丼", "F:ご飯|温かいご飯"]
      - [transfer, "F:@4"]   # ? 煮汁ごと (with its cooking liquid) read as a manner of the transfer, not a second object (NOTES 15)
      - [serve, "F:紅しょうが"]
