# Gold for d09-karaage.txt (batch B, written and annotated blind from the spec by helper H8; CC0-1.0).
id: d09-karaage
recipe: d09-karaage.txt
steps:
  - n: 1
    tasks:
      - [trim, "F:鶏肉|鶏もも肉"]
      - [cut]
  - n: 2
    tasks:
      - [add, "U:ポリ袋", "F:鶏肉|鶏もも肉", "A:しょうゆ", "A:酒", "F:おろしにんにく", "F:おろししょうが", "A:ごま油"]  # group ＊
      - [knead, "S:よく"]
      - [rest, "E:冷蔵庫", "S:30分"]
  - n: 3
    tasks:
      - [add, "F:溶き卵"]
      - [knead]
      - [mix, "F:片栗粉", "F:小麦粉"]   # relative clause; its head noun is no food word
      - [add]
      - [sprinkle]
  - n: 4
    tasks:
      - [heat, "A:揚げ油", "S:170℃"]
      - [add, "F:@3"]
      - [deep_fry, "S:3分"]
      - [transfer, "U:バット"]
      - [rest, "S:4分"]
  - n: 5
    tasks:
      - [heat, "A:揚げ油", "S:180℃"]
      - [add, "F:@4"]
      - [deep_fry, "S:1分"]
  - n: 6
    tasks:
      - [drain, "S:よく"]
      - [transfer, "U:器"]
      - [serve, "F:レモン"]
    dropped: [comment]   # ※ note after the full stop
