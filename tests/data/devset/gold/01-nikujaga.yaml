id: 01-nikujaga
recipe: 01-nikujaga.txt
steps:
  - n: 1
    tasks:
      # the topic じゃがいもは belongs to the first clause (皮をむいて); the later verbs have no written object
      - [peel, "F:じゃがいも"]
      - [cut]
      - [marinate, "A:水"]
  - n: 2
    tasks:
      # parallel construction with an elided verb: one task per food (rule 4)
      - [cut, "F:玉ねぎ"]
      - [cut, "F:にんじん"]
  - n: 3
    tasks:
      - [heat, "E:鍋", "A:サラダ油"]
      - [stir_fry, "F:豚肉|豚こま切れ肉", "C:medium"]
  - n: 4
    tasks:
      # 肉の色が変わったら / 油が回るまで are state clauses: no task, their foods not coded
      - [add, "F:@1", "F:@2"]
      - [stir_fry]
  - n: 5
    tasks:
      - [pour, "A:水"]
      - [boil]
      - [skim]
  - n: 6
    tasks:
      # 続いてAを。 names only ingredients: the complemented operation add (V')
      - [add, "A:醤油", "A:砂糖", "A:みりん", "A:酒"]
      - [cover]                     # 落とし蓋をする is 蓋をする
      - [simmer, "C:low", "S:15分"]
  - n: 7
    tasks:
      # 火を止める is the operation heat_off (no separate C code); 含ませる is not in the table
      - [heat_off]
      - [rest, "S:10分"]
  - n: 8
    tasks:
      # 完成です is in the same sentence as the action, so the sentence is kept
      - [transfer, "U:器"]
