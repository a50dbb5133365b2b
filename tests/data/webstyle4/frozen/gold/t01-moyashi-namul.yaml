# Gold for t01-moyashi-namul.txt (webstyle4, writer t: terse; written and annotated blind from the spec; CC0-1.0).
id: t01-moyashi-namul
recipe: t01-moyashi-namul.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:にんじん"]
  - n: 2
    tasks:
      - [boil, "E:鍋", "A:湯"]
      - [add, "F:にんじん"]
      - [parboil, "S:1分"]
      - [add, "F:もやし"]
      - [parboil, "S:1分"]   # さらに is a sequence word
  - n: 3
    tasks:
      - [drain, "U:ザル"]
      - [drain, "S:よく"]    # squeezing out the water is a second drain
  - n: 4
    tasks:
      - [add, "U:ボウル|ボール", "F:@3", "A:ごま油", "A:鶏ガラスープの素", "A:塩", "F:にんにく"]   # group ＊; grated garlic is a food (F)
      - [mix]
  - n: 5
    tasks:
      - [transfer, "U:器"]
      - [sprinkle, "F:ごま|白いりごま"]
    dropped: [comment]   # storage remark
