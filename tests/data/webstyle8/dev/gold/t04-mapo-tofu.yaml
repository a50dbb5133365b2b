# Gold for t04-mapo-tofu.html (webstyle8, writer t: a translated foreign-cuisine site; written and annotated blind
# from the spec; CC0-1.0). HTML with JSON-LD in an @graph (WebSite, BreadcrumbList, Recipe); three HowToSections,
# steps numbered 1…7 across them; group headers "【A】" "【B】" as ingredient strings at the end of the list; the
# HTML body is not annotated.
id: t04-mapo-tofu
recipe: t04-mapo-tofu.html
steps:
  - n: 1
    tasks:
      - [cut, "F:豆腐|絹ごし豆腐"]    # 2cm角: a size
      - [boil, "E:鍋", "A:お湯|湯"]   # 沸かす
      - [add, "A:塩"]                 # ひとつまみ: a quantity; （分量外）: an aside
      - [parboil, "F:豆腐|絹ごし豆腐", "C:low", "S:2分"]   # ほど dropped
      - [drain, "U:ザル"]             # ザルにあげる
    dropped: [comment]                # こうすると…: a reason
  - n: 2
    tasks:
      - [cut, "F:長ネギ", "F:ニンニク", "F:ショウガ"]
  - n: 3
    tasks:
      - [heat, "E:中華鍋|鍋", "C:high"]
      - [rest, "A:サラダ油"]          # ? なじませる (coating the wok) as listed (webstyle7 NOTES 11b)
      - [add, "F:豚ひき肉"]
      - [stir_fry, "S:よく"]          # カリッとするまで: a state
  - n: 4
    tasks:
      - [heat]                        # ? 火を弱める: a heat task; no C, no level word is written
      - [add, "A:豆板醤", "A:甜麺醤", "A:豆豉"]   # ? group 【A】; 豆豉 (fermented beans) typed A as a seasoning
      - [stir_fry]                    # 香りが出るまで: a state
      - [add, "F:長ネギ", "F:ニンニク", "F:ショウガ"]   # 半量: a quantity
      - [stir_fry]
  - n: 5
    tasks:
      - [pour, "A:鶏ガラスープ", "A:醤油", "A:紹興酒", "A:砂糖"]   # group 【B】; a stock is A
      - [boil]                        # 煮立ったら
      - [add, "F:豆腐|絹ごし豆腐"]
      - [simmer, "C:low", "S:3分"]    # 煮込む (the third sentence)
    dropped: [comment]                # ? the second sentence: 押す and 沈める have no row (webstyle7 NOTES 4); 崩れないように negated
  - n: 6
    tasks:
      - [mix, "F:片栗粉", "A:水|水（水溶き片栗粉用）"]   # 溶く; 分量の: no code; 〜ておき
      - [heat_off]                    # いったん: not S
      - [pour, "S:3回"]               # ? 3回に分けて: a count (rule 7); 回し入れる
      - [mix, "S:すばやく"]           # そのつど: no code
  - n: 7
    tasks:
      - [heat, "C:high"]              # 強火にする; 再び: not S
      - [boil, "S:30秒"]              # 煮立たせる; ほど dropped
      # とろみがついたら: a state
      - [pour, "F:長ネギ", "A:ラー油"]   # 回しかける; 残りの: no code
      - [transfer, "U:器"]
      - [sprinkle, "A:花椒|花椒（ホアジャオ）"]   # spices are A; たっぷり: a quantity
