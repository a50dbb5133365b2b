# Gold for a01-atsuryoku-nikujaga.html (webstyle11, writer a: an appliance maker's recipe page; written and annotated
# blind from the spec; CC0-1.0). HTML with JSON-LD, HowToSteps with `name` (a title: not annotated) and `text`; a group
# header 「【A】」 inside recipeIngredient; the menu-number and pressure lines of the description and body not annotated.
id: a01-atsuryoku-nikujaga
recipe: a01-atsuryoku-nikujaga.html
steps:
  - n: 1
    tasks:
      - [peel, "F:じゃがいも"]        # 皮をむく
      - [cut]                         # 4等分に: a size, not S
      - [marinate, "A:水", "S:5分"]   # さらす
      - [cut, "F:玉ねぎ"]             # くし形切り, the verb shared (rule 4)
      - [cut, "F:にんじん"]
      - [cut, "F:さやいんげん"]
  - n: 2
    tasks:
      - [add, "E:内鍋|電気圧力鍋", "F:牛肉|牛こま切れ肉", "F:じゃがいも", "F:にんじん", "F:玉ねぎ"]   # ? 内鍋 (the cooker's pot) typed E
      - [add, "A:水", "A:しょうゆ", "A:砂糖", "A:みりん", "A:酒"]   # A
  - n: 3
    tasks:
      - [cover, "E:内鍋|電気圧力鍋"]   # ? ふたを閉める read as 蓋をする (rule 15); セットする has no row: its E word attaches to the cover (rule 5); 圧力切替を合わせる (a valve, not mixing): no task
  - n: 4
    dropped: [no-cooking, conditional]   # ? pressing keys on the appliance: no listed verb, an act outside cooking motions; 手動の場合は…設定
  - n: 5
    tasks:
      - [rest]                        # ? そのまま置く until the pin drops (a wait; the bracketed 約15分 gives no codes); 加圧が終わったら: no row
  - n: 6
    tasks:
      - [cover]                       # ? ふたを開ける read as 蓋を取る
      - [add, "F:さやいんげん"]
      - [rest, "S:5分"]               # おく with a duration; ? 保温で: a mode of the appliance, no code
  - n: 7
    tasks:
      - [mix, "S:さっと"]
      - [transfer, "U:器"]
  - n: 8
    dropped: [comment, reference]     # ? information on models; a pointer to the manual's menu list (rule 16 names recipes only)
