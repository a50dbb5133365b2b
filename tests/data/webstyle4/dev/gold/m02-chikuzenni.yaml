# Gold for m02-chikuzenni.txt (webstyle4, writer m: recipe media; written and annotated blind from the spec; CC0-1.0).
# Steps are blocks separated by blank lines; each line of a block ends a sentence.
id: m02-chikuzenni
recipe: m02-chikuzenni.txt
steps:
  - n: 1
    tasks:
      - [marinate, "F:干ししいたけ", "A:水"]   # たっぷり is a quantity
      - [rest, "E:冷蔵庫", "S:ひと晩"]        # 置く with a time is rest (rule 11)
      - [trim]                                 # 軸 not coded
      - [cut]                                  # そぎ切りにする: a 〜切りにする verb
    dropped: [not-procedure]   # heading on its own line (rule 9)
  - n: 2
    tasks:
      - [wash, "F:ごぼう", "T:たわし"]   # ? scrub-wash compound: the scrub verb has no operation, so the wash half decides (rule 4, NOTES 10)
      - [cut]
      - [marinate, "A:水"]
      - [peel, "F:れんこん"]
      - [cut]
      - [marinate, "A:水"]
      - [peel, "F:にんじん", "F:里いも"]
      - [cut]
    dropped: [not-procedure, comment]   # heading; POINT line (its bitterness-out verb is not skim)
  - n: 3
    tasks:
      - [cut, "F:こんにゃく"]          # ちぎる is cut; the hand is no tool code
      - [parboil, "A:熱湯|湯", "S:2分"]
      - [drain, "U:ザル"]
      - [trim, "F:鶏肉|鶏もも肉"]      # 脂 not coded
      - [cut]
      - [trim, "F:絹さや"]             # 筋 not coded
      - [parboil, "A:塩"]              # ? 塩ゆでにする read as the parboil verb with its salt (NOTES 10)
      - [cut]
  - n: 4
    tasks:
      - [heat, "E:鍋", "A:ごま油", "C:medium"]
      - [add, "F:鶏肉|鶏もも肉"]       # 皮目から only locates
      - [bake]                         # 焼きつける: the first verb (rule 4)
      # colour-change clause: state
      - [drain, "F:ごぼう", "F:れんこん"]   # what it removes (水け) is not coded (rule 6)
      - [add]
      - [add, "F:にんじん", "F:里いも", "F:こんにゃく", "F:しいたけ|干ししいたけ"]
      - [stir_fry]                     # the oil-coats-everything clause is a state clause; its 油 is not coded
    dropped: [not-procedure]
  - n: 5
    tasks:
      - [add, "A:だし汁", "A:しいたけの戻し汁|戻し汁", "A:酒", "A:砂糖", "A:みりん", "A:しょうゆ"]   # ? group 煮汁 by its name; the soaking liquid typed as a stock (NOTES 16)
      - [heat, "C:high"]
      - [boil]
      - [skim]
      - [cover]                        # drop lid
      - [simmer, "C:medium", "S:20分"]  # slightly-low medium heat is medium
    dropped: [not-procedure, conditional]   # heading; ※ note with a condition
  - n: 6
    tasks:
      - [cover]                        # lid off
      - [heat, "C:medium"]
      # shaking the pot (ゆする) is not in the table: its E and S attach to the next task (rule 5)
      - [simmer, "E:鍋", "S:ときどき"]  # ? 〜ながら with an unlisted verb; the until clause is a state clause
      - [transfer, "U:器"]
      - [sprinkle, "F:@3|絹さや"]
    dropped: [not-procedure, comment]   # heading; source line (rule 16)
