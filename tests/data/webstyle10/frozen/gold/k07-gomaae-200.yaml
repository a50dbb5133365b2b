# Gold for k07-gomaae-200.txt (webstyle10, writer k: a school-lunch centre's work sheet; written and annotated
# blind from the spec; CC0-1.0). Group 【A】 named by its mark; the mixture is called 和え衣 (not a group name).
id: k07-gomaae-200
recipe: k07-gomaae-200.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:ほうれん草"]         # 切り落とす (rule 4)
      - [wash, "S:3回"]               # ? 水を替えて: 替える has no row, its S word attaches to the next task (rule 2b); the water not coded
  - n: 2
    tasks:
      - [cut, "F:にんじん"]
  - n: 3
    tasks:
      - [boil, "E:回転釜", "A:湯"]    # 湯を沸かす; ? 回転釜 typed E
      - [parboil, "F:にんじん", "F:もやし", "F:ほうれん草"]   # 〜の順に
    dropped: [comment]                # ? a core-temperature target with no verb
  - n: 4
    tasks:
      # 茹で上がったら: restates the parboil just instructed, across the step boundary (rule 13)
      - [transfer, "A:冷水"]          # ? 冷水にとる: 取る into something
      - [rest, "E:真空冷却機", "S:10℃以下|10℃"]   # ? 冷却する as 冷やす (rule 15); 真空冷却機 typed E
  - n: 5
    tasks:
      - [cut, "F:ほうれん草"]         # 着用する has no row
  - n: 6
    tasks:
      - [drain, "F:野菜", "S:固く"]   # 絞る; ? 固く as S (webstyle9 NOTES 17)
  - n: 7
    tasks:
      - [mix, "U:ボウル", "F:白すりごま|すりごま", "A:砂糖", "A:しょうゆ"]   # 混ぜ合わせる; A: the group; 作る has no row
  - n: 8
    tasks:
      - [mix, "F:野菜", "F:和え衣"]   # 和える; the bracketed time gives no codes (rule 1)
    dropped: [comment]                # a reason (〜と…なる)
  - n: 9
    excluded: no-cooking              # ? a retained inspection sample (検食): 取り分ける, 保存する not cooking the dish
