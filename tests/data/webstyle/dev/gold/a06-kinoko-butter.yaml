# Gold for a06-kinoko-butter.json (schema.org Recipe as JSON-LD; written for this project, CC0-1.0; annotated blind from the spec).
# Steps are the recipeInstructions HowToStep objects, numbered from 1.
id: a06-kinoko-butter
recipe: a06-kinoko-butter.json
steps:
  - n: 1
    tasks:
      - [cut, "F:しめじ"]  # cut-off compound takes its first verb (rule 4); ? the cut-off stem base is the removed part, not coded (as the seed in puripuri-1)
      - [mix]  # ? the loosen verb is listed under mix with no sense restriction, so separating the cluster is mix
      - [cut, "F:エリンギ"]
      - [cut, "F:かさ|エリンギ"]  # ? food part named alone: F with its ingredient (as the white in puripuri-5)
      - [cut, "F:軸|エリンギ"]  # parallel construction with the verb elided: one task per food (rule 4)
  - n: 2
    tasks:
      - [trim, "F:しいたけ|生しいたけ"]
      - [cut]  # ? into-four-equal-parts with the verb elided: cut, as the equal division in puripuri-4
      - [cut, "F:にんにく"]
  - n: 3
    tasks:
      - [add, "E:フライパン", "A:バター", "F:にんにく"]
      - [heat, "C:low"]
      - [dissolve, "A:バター"]  # intransitive melt clause codes its subject (rule 14); the aroma clause is a state
      - [add, "F:きのこ"]  # ? generic word for all the mushrooms: coded as written, no list form fits it alone
      - [stir_fry, "C:medium"]
  - n: 4
    tasks:
      - [pour, "A:しょうゆ"]  # ? the pan-side word names a place on the pan, not a cookware code
      - [add, "A:バター"]
      - [stir_fry, "S:さっと"]
  - n: 5
    tasks:
      - [season, "A:塩", "A:こしょう"]
      - [cut, "F:小ねぎ"]  # relative clause (rule 12)
      - [sprinkle, "F:小ねぎ"]  # sprinkle-in compound takes its first verb (rule 4)
      - [mix]  # ? one-stir noun + suru taken as mix (rule 15)
      - [transfer, "U:器"]
    dropped: [comment]
