# Gold for d02-nasu-hikiniku.txt (batch B, written and annotated blind from the spec by helper H8; CC0-1.0).
id: d02-nasu-hikiniku
recipe: d02-nasu-hikiniku.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:なす"]   # cut-off compound takes the first verb (rule 4)
      - [cut]
      - [cut]             # the sequence word before it is not S (rule 7)
      - [marinate, "A:水", "S:5分"]
      - [wipe, "T:ペーパータオル"]
  - n: 2
    tasks:
      - [mix, "A:みそ", "A:砂糖", "A:みりん", "A:水", "S:よく"]  # group B ends at the blank line: the spring onion is not in it
  - n: 3
    tasks:
      - [heat, "E:フライパン", "A:サラダ油", "C:medium"]
      - [transfer, "F:なす"]   # line-up-and-put-in compound takes the first verb (rule 4)
      - [cover]
      - [bake, "S:3分"]
      - [flip]
      - [bake, "S:2分"]
      # wilting clause: state
      - [transfer]
    dropped: [comment]  # POINT line
  - n: 4
    tasks:
      - [add, "E:フライパン", "F:ひき肉|豚ひき肉", "F:しょうが"]
      - [mix, "T:ヘラ"]
      - [stir_fry]
  - n: 5
    tasks:
      - [add, "F:なす"]
      - [add, "A:みそ", "A:砂糖", "A:みりん", "A:水"]
      - [stir_fry]
      - [transfer, "U:器"]
      - [sprinkle, "F:小ねぎ"]
