# Gold for s01-millefeuille-nabe.json (webstyle7, writer s: supermarket / food-brand / cooperative recipe cards;
# written and annotated blind from the spec; CC0-1.0). JSON-LD, HowToSteps with name, text and url: only the text is
# a step (the name is a title, not a sentence; NOTES); 【スープ】 as an ingredient string is a group header.
id: s01-millefeuille-nabe
recipe: s01-millefeuille-nabe.json
steps:
  - n: 1
    tasks:
      # はがす has no row (webstyle6 NOTES 9); 1枚ずつ: quantity
      - [transfer, "F:白菜", "F:豚肉|コープみどり 国産豚バラうす切り|国産豚バラうす切り|豚バラうす切り"]   # 重ねる; the topic food goes to the first task; 3〜4段にする: no row
  - n: 2
    tasks:
      # ? 重ねたもの: the relative clause restates the transfer just instructed, across the step boundary (rule 13; NOTES); もの is no food word
      - [cut]                       # 5cm幅: a size
      - [cut, "F:えのきたけ"]       # 切り落とす (rule 4); 根元: a part
      - [mix]                       # ? ほぐす is listed under mix, taken as written
      - [cut, "F:しょうが"]
  - n: 3
    tasks:
      - [add, "E:土鍋|鍋"]          # ? 詰める read as 入れる (rule 15); 外側, 切り口: parts; 隙間なく: no code
      - [transfer, "F:えのきたけ", "F:しょうが"]   # のせる; 真ん中に: a place
  - n: 4
    tasks:
      - [mix, "A:水", "A:みどりの白だし|白だし", "A:酒"]   # 【スープ】を合わせる: the group's members
      - [pour]                      # 注ぐ
      - [cover]
      - [heat, "C:medium"]
      - [boil]                      # 煮立ったら
      - [heat, "C:low"]             # 弱火にする
      - [simmer, "S:10〜12分"]      # 豚肉に火が通るまで: a state clause, its food not coded
  - n: 5
    dropped: [conditional, comment] # お好みで… (the only action, rule 8; つける has no row); a ※ safety note
