# Gold for r02-kabocha-potage.txt (webstyle7, writer r: a restaurant chef's column; written and annotated blind
# from the spec; CC0-1.0). One step a line, numbered 「1)」; blender and sieve (裏ごし).
id: r02-kabocha-potage
recipe: r02-kabocha-potage.txt
steps:
  - n: 1
    tasks:
      - [trim, "F:かぼちゃ", "T:スプーン"]   # 種とわたを取り除く; the parts are not coded
      - [peel]
      - [cut]
    dropped: [comment]              # ? 〜ので…むいておきましょう: advice that restates the peel (rule 8)
  - n: 2
    tasks:
      - [cut, "F:玉ねぎ"]           # 繊維に沿って: a direction, no code
  - n: 3
    tasks:
      - [add, "E:鍋", "A:バター"]
      - [dissolve, "C:low"]         # 溶かす
      - [stir_fry, "F:玉ねぎ", "S:5分", "S:じっくり"]   # 色づけないように: negated; しんなりするまで: a state
    dropped: [comment]              # a warning (〜と…ので、注意してください)
  - n: 4
    tasks:
      - [add, "F:かぼちゃ"]
      - [rest, "A:バター"]          # ? なじませる is listed under rest, taken as written though the sense is coating
      - [pour, "A:水", "A:コンソメ（顆粒）|コンソメ"]   # 注ぐ
  - n: 5
    tasks:
      - [boil]                      # 煮立ったら
      - [heat, "C:low"]             # 弱火にする
      - [skim]
      - [cover]
      - [simmer, "S:15分"]          # かぼちゃがやわらかくなるまで: a state, its food not coded
  - n: 6
    tasks:
      - [heat_off]
      - [rest]                      # 粗熱を取る
      - [transfer, "E:ミキサー"]    # a blender typed E (webstyle6 NOTES 14)
      - [mix]                       # 攪拌する (webstyle6 NOTES 9); the until-smooth clause is a state
  - n: 7
    tasks:
      - [drain, "U:ざる|ザル"]      # ? 裏ごしする read as 漉す (rule 15); さらに here is "further", a sequence word
    dropped: [comment]              # ひと手間ですが…仕上がりになります
  - n: 8
    tasks:
      - [transfer, "E:鍋"]          # 戻す
      - [add, "F:牛乳", "F:生クリーム"]
      - [heat, "C:low"]             # 温めながら
      - [season, "A:塩", "A:白こしょう|こしょう"]   # 味を調える
      # second sentence: kept, it has an action (section 2); 沸騰させると is a hypothetical reason, no task
      - [boil]                      # ? ふつふつしてきたら read as 煮立つ (webstyle6 NOTES 9); 鍋肌 is a part
      - [heat_off]
  - n: 9
    tasks:
      - [transfer, "U:ボウル|ボール"]
      - [rest]                      # 冷やして; 底を氷水に当てて: あてる has no row, the ice water is not carried (webstyle6 NOTES 11)
      - [rest, "E:冷蔵庫", "S:2時間以上|2時間"]
  - n: 10
    tasks:
      - [pour, "U:器"]              # 注ぐ
      - [pour, "F:生クリーム"]      # ? たらす as pour (webstyle6 NOTES 9); an optional clause kept in a sentence with another action (rule 8)
