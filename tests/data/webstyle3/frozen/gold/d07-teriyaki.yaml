# Gold for d07-teriyaki.txt (batch B, written and annotated blind from the spec by helper H8; CC0-1.0).
id: d07-teriyaki
recipe: d07-teriyaki.txt
steps:
  - n: 1
    tasks:
      - [trim, "F:鶏肉|鶏もも肉"]     # the fat removed is not coded
      - [cut, "T:包丁"]              # the put-the-knife-in phrase is listed under cut
      # hole-making verb not in the table: its tool attaches to the next task (rules 2b, 5)
      - [knead, "T:フォーク", "A:塩", "A:酒"]   # group (a)
      - [rest, "S:10分"]
  - n: 2
    tasks:
      - [cut, "F:ししとう"]
      - [mix, "A:しょうゆ", "A:みりん", "A:砂糖", "A:酒"]   # group (b)
  - n: 3
    tasks:
      - [wipe, "F:鶏肉|鶏もも肉", "T:ペーパータオル"]
      - [sprinkle, "F:片栗粉", "S:薄く"]
  - n: 4
    tasks:
      - [add, "E:フライパン", "A:サラダ油"]
      - [add, "F:鶏肉|鶏もも肉"]
      - [heat, "C:medium"]
      # press-down verb not in the table: its tool attaches to the next task
      - [bake, "T:フライ返し", "S:5〜6分"]
      # browned clause: state, its adverb not coded
      - [flip]
      - [add, "F:ししとう"]
      - [cover]
      - [bake, "C:low", "S:4分"]
      - [flip, "F:ししとう"]
      - [bake]      # ? intransitive temporal clause of bake after a flip: a task (rules 13, 14)
      - [transfer]
    dropped: [not-procedure]
  - n: 5
    tasks:
      - [wipe, "T:ペーパータオル", "E:フライパン"]
      - [add, "A:しょうゆ", "A:みりん", "A:砂糖", "A:酒"]
      - [boil, "C:medium"]
      - [flip, "F:鶏肉|鶏もも肉"]
      - [simmer]
    dropped: [not-procedure]
  - n: 6
    tasks:
      - [cut]
      - [transfer, "U:器"]
      - [serve, "F:ししとう"]
      - [pour, "E:フライパン", "F:たれ"]   # the pan stands in a relative clause with no listed verb: attaches to the next task (rule 5)
