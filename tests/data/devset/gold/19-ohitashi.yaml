id: 19-ohitashi
recipe: 19-ohitashi.txt
steps:
  - n: 1
    tasks:
      - [wash, "F:ほうれん草", "S:よく"]         # 根元 (a part) is not a code
  - n: 2
    tasks:
      - [boil, "E:鍋", "A:お湯|湯"]
      - [add, "A:塩"]                            # 少々 is a quantity; (分量外) gives no code (rule 1)
      - [add, "F:ほうれん草"]
      - [parboil, "S:1分"]
  - n: 3
    tasks:
      # 冷水にとる: 取る into something is transfer; the water is its destination (A)
      - [transfer, "A:冷水|水"]                  # すぐに is a sequence word
      - [rest]                                  # 冷ます
      - [drain, "S:しっかり"]                    # 絞る
  - n: 4
    tasks:
      - [cut]                                   # 4cm長さ is a size
      - [transfer, "U:器"]
      # relative clause 混ぜ合わせた gives mix (rule 2); its head ☆ is the object of the main verb
      - [mix]
      - [pour, "A:めんつゆ", "A:水"]
  - n: 5
    tasks:
      - [transfer, "F:かつお節"]                 # のせる; 出来上がり is in the same sentence
