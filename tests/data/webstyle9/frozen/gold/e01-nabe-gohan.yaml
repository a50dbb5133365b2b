# Gold for e01-nabe-gohan.txt (webstyle9, writer e: a school 家庭科 調理実習 handout; written and annotated blind from
# the spec; CC0-1.0). One step a line, 「1.」 numbers; the 【めあて】 and 【班の分担】 lines are description.
id: e01-nabe-gohan
recipe: e01-nabe-gohan.txt
steps:
  - n: 1
    tasks:
      - [add, "U:ボウル", "F:米"]
      - [pour, "A:水"]                # 注ぐ
      - [mix, "S:手早く"]             # ? 手早く: a manner adverb (as すばやく); 水を捨てる: 捨てる has no row
      - [wash, "S:3回"]               # 研ぐ; 水をかえながら: かえる has no row
  - n: 2
    tasks:
      - [drain, "U:ザル"]             # ザルにあげる
      - [drain]                       # 水を切る
      - [add, "E:鍋", "F:米", "A:水"] # 厚手の: no code; 分量の: no code
      - [marinate, "S:30分以上|30分"] # ? 浸水させる as marinate (rule 15)
  - n: 3
    tasks:
      - [cover]
      - [heat, "C:medium"]            # 中火にかける
    dropped: [comment]                # a warning: ふたは開けない (a negation); （約8分） an aside
  - n: 4
    tasks:
      - [boil]                        # 沸騰したら (rule 3)
      - [heat, "C:low"]
      - [simmer, "S:13分"]            # 炊く
  - n: 5
    tasks:
      - [heat_off]
      - [rest, "S:10分"]              # 蒸らす; ふたをしたまま: a state kept
  - n: 6
    tasks:
      - [mix, "T:しゃもじ", "S:大きく"]   # ? 大きく: a manner adverb; 底から: no code
      - [transfer, "U:茶わん"]        # ? よそう as 盛る (rule 15); 茶わん typed U
  - n: 7
    dropped: [not-procedure, no-cooking, comment]   # ? 【試食・片付け】 a step title the step carries out (rule 9, its own sentence); tasting and writing; a cleaning tip (〜と洗いやすい)
