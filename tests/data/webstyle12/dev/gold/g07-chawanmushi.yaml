# Gold for g07-chawanmushi.txt (webstyle12, writer g: an AI chatbot's answer pasted by a user; written and annotated
# blind from the spec; CC0-1.0). Recipe data, steps as blocks separated by blank lines, each `N)` + a **bold** title
# line + "- " bullet lines (+ a 💡 / ⚠️ line); an unnumbered closing block.
id: g07-chawanmushi
recipe: g07-chawanmushi.txt
steps:
  - n: 1
    tasks:
      - [trim, "F:鶏ささみ"]          # 筋を取る
      - [cut]                         # そぎ切りにする
      - [sprinkle, "A:酒"]            # ふっておく; 少々: a quantity
      - [peel, "F:えび"]              # 殻をむく
      - [trim]                        # 背ワタを取り除く
      - [trim, "F:しいたけ"]          # 石づきを取る
      - [cut]                         # 薄切りにする
    dropped: [not-procedure]          # the title line (rule 9)
  - n: 2
    tasks:
      - [crack, "U:ボウル", "F:卵"]   # 割りほぐす (rule 4: 割る)
      - [mix, "T:菜箸", "S:静かに"]   # 泡立てないように: a negated purpose, no whisk task
      - [rest, "A:だし汁"]            # 冷ましただし汁: a relative clause (rule 12)
      - [add, "A:だし汁", "A:薄口醤油", "A:みりん", "A:塩"]
      - [mix]
      - [drain, "U:ザル"]             # 漉す
    dropped: [not-procedure, comment] # the title; 💡ポイント
  - n: 3
    tasks:
      - [add, "U:器", "F:鶏ささみ", "F:えび", "F:しいたけ", "F:かまぼこ"]
      - [pour, "F:卵液", "S:静かに"]  # 注ぐ
      - [skim, "T:スプーン"]          # ? すくい取る (rule 4): すくう has no row; taking foam off read as skim (rule 15); 泡 not coded (rule 6)
      - [cover, "U:アルミホイル"]     # ふたをする; a foil covering typed U (section 1)
    dropped: [not-procedure]
  - n: 4
    tasks:
      - [transfer, "E:蒸し器", "U:器"]   # ? 並べる; 蒸気の上がった: a state; 蒸し器 typed E (webstyle11 蒸器)
      - [steam, "C:high", "S:2分"]
      - [cover]                       # ? 蓋をずらす read as 蓋をする (as g05 6)
      - [heat, "C:low"]
      - [steam, "S:12〜15分"]         # さらに not S
    dropped: [not-procedure, comment] # the title; ⚠️ a warning
  - n: 5
    tasks:
      - [transfer, "F:三つ葉"]        # のせる; 完成！ in the same sentence
    dropped: [not-procedure, no-cooking, comment]   # the title; a skewer check (webstyle11 NOTES 10); 熱いうちにどうぞ
  - n: 6
    excluded: comment                 # the chatbot's closing lines
