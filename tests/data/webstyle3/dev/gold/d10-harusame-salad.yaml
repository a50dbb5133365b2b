# Gold for d10-harusame-salad.txt (batch B, written and annotated blind from the spec by helper H8; CC0-1.0).
# Steps are blocks separated by blank lines.
id: d10-harusame-salad
recipe: d10-harusame-salad.txt
steps:
  - n: 1
    tasks:
      - [boil, "E:鍋", "A:湯"]
      - [add, "F:春雨|緑豆春雨"]
      - [parboil]
      # the boiled-up clause restates the boil just instructed (rules 2a, 13): no task
      - [drain, "U:ザル"]
      - [wash, "A:冷水"]
      - [drain, "S:しっかり"]
      - [cut, "T:キッチンばさみ"]
  - n: 2
    tasks:
      - [cut, "F:きゅうり"]
      - [cut]
      - [sprinkle, "A:塩"]
      - [rest, "S:5分"]
      - [drain]
      - [cut, "F:にんじん", "F:ハム"]
  - n: 3
    tasks:
      - [add, "U:ボウル", "A:酢", "A:砂糖", "A:しょうゆ", "A:ごま油"]   # ? dashed header line read as a group header named 甘酢だれ
      - [mix, "S:よく"]
      - [add, "F:@1", "F:@2"]
      - [mix, "S:さっくりと"]
  - n: 4
    tasks:
      - [rest, "E:冷蔵庫", "S:15分"]
      - [transfer, "U:器"]
      - [sprinkle, "F:白いりごま"]
    dropped: [reference]   # pointer to another recipe with a link (rule 16)
