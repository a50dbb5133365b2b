# Gold for a02-hotcook-curry.txt (webstyle11, writer a: an appliance maker's recipe page for an automatic cooker with a
# stirring unit; written and annotated blind from the spec; CC0-1.0). Menu, key presses, 予約 and 保温 lines.
id: a02-hotcook-curry
recipe: a02-hotcook-curry.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:鶏もも肉"]
      - [sprinkle, "A:塩"]
  - n: 2
    tasks:
      - [cut, "F:玉ねぎ"]
      - [cut, "F:トマト"]
      - [cut, "F:にんじん"]
  - n: 3
    tasks:
      - [add, "E:内鍋|自動調理鍋", "F:トマト", "F:玉ねぎ", "F:にんじん", "F:鶏肉|鶏もも肉"]   # ? 内鍋 typed E
      - [transfer, "F:にんにく|にんにく（すりおろし）", "F:しょうが|しょうが（すりおろし）"]   # のせる; ? grated fresh garlic and ginger typed F
    dropped: [comment]                # 水は加えない: negated
  - n: 4
    excluded: no-cooking              # ? fitting the stirring unit and setting the pot (取り付ける, セットする: no row)
  - n: 5
    dropped: [no-cooking, conditional]   # ? choosing a menu and pressing start; 予約する場合は…
  - n: 6
    tasks:
      - [cover]                       # ? ふたを開ける as 蓋を取る; 報知音が鳴ったら: no row
      - [crack, "A:カレールウ"]       # ? 割り入れる (rule 4: 割る) of roux blocks, as webstyle10 read 割る of chocolate
  - n: 7
    tasks:
      - [cover]                       # ? ふたを閉める; 再び not S
      - [heat, "S:5分"]               # ? 「まぜる」キー: a key's name in quotes, no task
      - [dissolve, "A:ルウ|カレールウ"]   # ? ルウが溶けたら (rule 14); 保温に切り替える has no row
  - n: 8
    tasks:
      - [transfer, "U:器", "F:ご飯"]
      - [pour, "F:カレー"]            # かける; the dish as an intermediate product (F)
