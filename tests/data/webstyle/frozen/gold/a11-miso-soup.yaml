# Gold for a11-miso-soup.html (HTML page with a schema.org Recipe in JSON-LD; written for this project, CC0-1.0; annotated blind from the spec).
# Steps are the recipeInstructions HowToStep objects, numbered from 1.
id: a11-miso-soup
recipe: a11-miso-soup.html
steps:
  - n: 1
    tasks:
      - [marinate, "F:乾燥わかめ", "A:水", "S:5分"]
      # ? the put-back verb in its rehydrate sense restates the soak: no transfer task
      - [drain]
    dropped: [comment]
  - n: 2
    tasks:
      - [cut, "F:豆腐|絹ごし豆腐"]
      - [cut, "F:長ねぎ"]  # parallel construction, verb elided once
  - n: 3
    tasks:
      - [add, "E:小鍋", "A:だし汁"]  # the get-a-pan clause has no operation: its pan attaches to the next task (rule 5)
      - [heat, "C:medium"]
      - [boil]
      - [add, "F:豆腐|絹ごし豆腐"]
  - n: 4
    tasks:
      - [boil]  # an add lies between the two come-to-a-boil clauses: a task again (rule 13)
      - [heat]  # lower-the-heat verb, no heat-level word
      - [add, "F:わかめ|乾燥わかめ"]
      - [mix, "A:味噌"]  # dissolve-in compound of the mix verb takes its first verb (rule 4)
  - n: 5
    tasks:
      - [sprinkle, "F:長ねぎ"]
      - [heat_off]
      - [transfer, "U:お椀"]
    dropped: [comment]  # note-mark tip (a negated boil inside advice)
