# Gold for a05-ovenrange-gratin.txt (webstyle11, writer a: an appliance maker's recipe page for a microwave oven;
# written and annotated blind from the spec; CC0-1.0). 【使用メニュー】/【付属品】 lines in the description; 角皿.
id: a05-ovenrange-gratin
recipe: a05-ovenrange-gratin.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:玉ねぎ"]
      - [cut, "F:鶏肉|鶏もも肉"]
  - n: 2
    tasks:
      - [boil, "E:鍋", "A:湯"]        # 湯を沸かす
      - [parboil, "F:マカロニ|マカロニ（早ゆで）"]   # 袋の表示時間どおりに: not S
      - [drain, "U:ザル"]             # ザルにあげる
  - n: 3
    tasks:
      - [add, "U:耐熱ボウル|ボウル", "A:バター", "F:玉ねぎ"]
      - [cover, "U:ラップ"]           # ラップをかける (webstyle10 NOTES 9)
      - [microwave, "E:レンジ|電子レンジ", "S:2分"]   # 600W: not S
  - n: 4
    tasks:
      - [add, "F:薄力粉"]
      - [mix]                         # 粉っぽさがなくなるまで: a state
      - [add, "F:牛乳", "S:少しずつ"]
      - [mix, "T:泡立て器"]
  - n: 5
    tasks:
      - [add, "F:鶏肉|鶏もも肉", "A:コンソメ|コンソメ（顆粒）"]
      - [microwave, "S:4分"]          # ? 加熱する with no レンジ word in the sentence, read by the step's appliance; ラップなしで: no code
      - [transfer]                    # 取り出す
      - [mix, "S:よく"]
      - [microwave, "S:2分"]          # ? as above; さらに: not S
      - [season, "A:塩・こしょう|塩|こしょう"]   # 味を調える; とろみがついたら: a state
  - n: 6
    tasks:
      - [add, "F:@2|マカロニ"]
      - [mix]
      - [add, "U:器"]                 # 耐熱の器に入れる
      - [transfer, "F:チーズ|ピザ用チーズ", "F:パン粉"]   # のせる
  - n: 7
    tasks:
      - [add, "U:角皿"]               # ? 入れる of the tray into the oven; 下段に: no code
      - [heat, "E:オーブン", "C:preheat", "S:230℃"]   # 予熱する
      - [transfer, "U:器", "U:角皿"]  # のせる; 予熱が終わったら: no row
      - [bake, "S:12〜15分"]
  - n: 8
    tasks:
      - [transfer, "T:ミトン"]        # ? 取り出す; ミトン typed T; 焼き上がったら restates the bake just instructed (rule 13); the 〜ので reason is inside the kept sentence
