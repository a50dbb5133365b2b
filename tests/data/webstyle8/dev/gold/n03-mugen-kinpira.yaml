# Gold for n03-mugen-kinpira.json (webstyle8, writer n: an SNS post turned recipe; written and annotated blind from
# the spec; CC0-1.0). JSON-LD, recipeInstructions ONE string with newlines and no numbers: each line one step
# (NOTES 1); emoji and hashtags.
id: n03-mugen-kinpira
recipe: n03-mugen-kinpira.json
steps:
  - n: 1
    tasks:
      - [wash, "F:ごぼう", "T:たわし"]   # ? こそげる (scrape) has no row: no task
  - n: 2
    tasks:
      - [cut]                         # ? 斜め薄切り, verb elided before →
      - [cut]                         # 千切りにする; ささがき is named only as not done (面倒なので)
  - n: 3
    tasks:
      - [marinate, "A:水", "S:5分"]   # さらす
      - [drain, "U:ザル"]             # ザルにあげる
  - n: 4
    tasks:
      - [cut, "F:にんじん"]           # 同じくらいの細さに: a size
  - n: 5
    tasks:
      - [heat, "E:フライパン", "A:ごま油"]   # 油を熱する: one task
      - [stir_fry, "F:ごぼう", "F:にんじん", "C:medium", "S:3分"]
  - n: 6
    tasks:
      - [add, "A:砂糖", "A:酒", "A:みりん", "A:しょうゆ"]
      - [stir_fry]                    # ? 炒め煮, a noun with the verb left out: compound, first verb 炒める (rule 4); 汁気がなくなるまで: a state
  - n: 7
    tasks:
      - [heat_off]
      - [sprinkle, "F:白ごま|ごま", "A:一味|一味唐辛子"]   # ふる; sesame F, chilli A
  - n: 8
    excluded: comment                 # ? a serving suggestion (お弁当にも入れてね) with hashtags
