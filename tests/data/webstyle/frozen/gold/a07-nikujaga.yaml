# Gold for a07-nikujaga.txt (written for this project, CC0-1.0; annotated blind from the spec).
id: a07-nikujaga
recipe: a07-nikujaga.txt
steps:
  - n: 1
    tasks:
      - [peel, "F:じゃがいも"]
      - [cut]
      - [marinate, "A:水", "S:5分"]
      - [cut, "F:玉ねぎ"]
      - [cut, "F:にんじん"]
      - [cut, "F:しらたき"]
      - [parboil, "S:さっと"]
      - [drain, "U:ザル"]
      - [trim, "F:絹さや"]
      - [add, "A:塩", "A:お湯"]  # relative clause: its head noun is coded here and on the main task (rule 12)
      - [parboil, "A:お湯", "S:30秒"]
      - [transfer, "A:冷水"]  # take-into-cold-water: the take verb into something is transfer
    dropped: [not-procedure, comment, conditional, comment, comment]  # heading; quote; if-large cut; the note line and its follow-up
  - n: 2
    tasks:
      - [heat, "E:鍋", "A:サラダ油", "C:medium"]
      - [add, "F:牛肉|牛こま切れ肉"]
      - [mix]
      - [stir_fry]
      - [drain, "F:じゃがいも", "S:よく"]  # relative clause modifies the first food only
      - [add, "F:じゃがいも", "F:にんじん", "F:玉ねぎ"]
      - [stir_fry]  # the oil-coats-everything clause is a state
    dropped: [not-procedure, comment]
  - n: 3
    tasks:
      - [add, "A:だし汁", "A:砂糖", "A:みりん", "A:酒"]
      - [heat, "C:high"]
      - [boil]
      - [skim]  # ? scoop-take compound: the first verb has no operation, the compound is the listed scum-removal
      - [add, "F:しらたき"]
      - [cover]  # ? the drop-lid is a lid: the lid idiom is cover
      - [simmer, "C:medium", "S:10分"]  # the about-word is not part of the duration
    dropped: [not-procedure, comment, comment, comment]
  - n: 4
    tasks:
      - [add, "A:しょうゆ"]
      - [simmer, "S:10〜15分"]  # until-soft clause is a state
      - [cover, "T:竹串"]  # ? lid-remove idiom means the listed lid-take (rule 15); the skewer of the state clause attaches here (rule 5)
      - [heat, "C:medium"]
      # the pan-shaking verb is not in the table: its pan and adverb have no later task in the sentence
      - [simmer, "F:煮汁"]  # reduced-down intransitive clause after another operation: a task coding its subject (rules 13, 14)
      - [heat_off]
    dropped: [not-procedure, comment, comment, comment, conditional]
  - n: 5
    tasks:
      - [rest, "S:しばらく"]  # ? put with a duration adverb (for a while) is rest (rule 11)
    dropped: [not-procedure, comment, comment]
  - n: 6
    tasks:
      - [transfer, "U:器"]
      - [cut, "F:@1|絹さや"]
      - [serve]
    dropped: [comment, conditional, reference, comment, comment]  # last: the editorial thanks line
