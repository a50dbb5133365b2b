# Gold for a07-atsuryoku-takikomi.txt (webstyle11, writer a: an appliance maker's recipe page for an electric pressure
# cooker; written and annotated blind from the spec; CC0-1.0). Group 【A】 ended by a blank line before 水.
id: a07-atsuryoku-takikomi
recipe: a07-atsuryoku-takikomi.txt
steps:
  - n: 1
    tasks:
      - [wash, "F:米"]                # 洗う (研ぐ in other recipes)
      - [drain, "U:ザル"]
      - [rest, "S:30分"]              # おく with a duration
  - n: 2
    tasks:
      - [cut, "F:鶏肉|鶏もも肉"]
      - [cut, "F:ごぼう"]             # ? ささがきにする read as a cut shape like 千切りにする
      - [marinate, "A:水"]            # さらす
      - [cut, "F:にんじん"]           # 細切り, the verb shared (rule 4)
      - [cut, "F:油揚げ"]             # ? 油抜きをする has no row (webstyle10 NOTES 11); the topic coded on the cut
  - n: 3
    tasks:
      - [add, "E:内鍋|電気圧力鍋", "F:米", "A:しょうゆ", "A:酒", "A:みりん", "A:和風だしの素"]   # ? 内鍋 typed E; A
      - [pour, "A:水"]                # 注ぐ; 目盛りまで: no code
      - [mix, "S:さっと"]
  - n: 4
    tasks:
      - [transfer, "F:鶏肉|鶏もも肉", "F:ごぼう", "F:にんじん", "F:油揚げ", "F:米"]   # ? 広げてのせる: two listed transfer verbs for one act, one task (webstyle10 NOTES 12); 米の上に: a food as destination
    dropped: [comment]                # negated (混ぜないこと)
  - n: 5
    tasks:
      - [cover]                       # ふたをする; the valve, the menu and the start key: no row
  - n: 6
    excluded: conditional             # 予約する場合は…
  - n: 7
    tasks:
      - [simmer]                      # ? 炊き上がったら (rule 3): the cooking was started by a key, not instructed by a verb, so no restatement
      - [cover]                       # ? ふたを開ける as 蓋を取る
      - [mix, "T:しゃもじ"]           # 底から全体を: no code
  - n: 8
    tasks:
      - [transfer, "U:茶碗"]
    dropped: [conditional]            # 〜てもよい: an optional action
