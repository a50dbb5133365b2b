# Gold for a08-chikuzenni.txt (written for this project, CC0-1.0; annotated blind from the spec).
id: a08-chikuzenni
recipe: a08-chikuzenni.txt
steps:
  - n: 1
    tasks:
      - [marinate, "F:干ししいたけ", "A:水"]  # the bracketed soaking time is an aside: no codes (rule 1)
      # ? the put-back verb is used in its rehydrate sense: it restates the soak, no transfer task
      # the rehydrated clause of the next sentence restates the soak too: no task
      - [trim]  # the stem is the removed part: not coded
      - [cut]
    dropped: [no-cooking]  # ? keep-the-liquid-aside: no listed operation, as puripuri-6's set-aside sentence
  - n: 2
    tasks:
      - [trim, "F:鶏肉|鶏もも肉"]
      - [cut]
      - [cut, "T:アルミホイル"]  # ? scrape verb not in the table: its foil (a tool in the hand) attaches to the next task, its food is not coded (rule 2b)
      - [marinate, "A:水"]
      - [peel, "F:れんこん"]
      - [cut]
      - [marinate, "A:酢水"]
      - [cut, "F:にんじん"]
      - [cut, "F:こんにゃく", "T:スプーン"]
      - [parboil, "S:2分"]
  - n: 3
    tasks:
      - [heat, "E:鍋", "A:ごま油"]
      - [add, "F:鶏肉|鶏もも肉"]
      - [bake]
      # the browned clause restates the bake: no task
      - [drain, "F:ごぼう", "F:れんこん"]
      - [add]
      - [add, "F:にんじん", "F:こんにゃく", "F:しいたけ|干ししいたけ"]
      - [stir_fry]
  - n: 4
    tasks:
      - [add, "F:しいたけの戻し汁", "A:砂糖", "A:みりん", "A:酒"]  # ? the recipe's own soaking liquid typed F (like its own 煮汁)
      - [boil, "C:medium"]
      - [skim]
      - [cover]
      - [simmer, "C:medium", "S:15分"]
      - [add, "A:しょうゆ"]
      - [simmer, "S:10分"]
    dropped: [no-cooking]  # a step of only tasting (rule 8)
  - n: 5
    tasks:
      - [cover]
      - [heat]  # raise-the-heat verb: heat with no heat-level word
      - [simmer, "E:鍋"]  # shaking verb not in the table: its pan attaches to the next task (rule 5); the almost-gone clause is a state
    dropped: [comment]
  - n: 6
    tasks:
      - [transfer, "U:器"]
      - [parboil, "F:絹さや"]  # ? salt-boil compound noun + suru taken as parboil; the salt inside the verb is not a separate code
      - [serve, "F:絹さや"]
    dropped: [comment]
