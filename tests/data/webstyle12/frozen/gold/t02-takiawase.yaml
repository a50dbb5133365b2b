# Gold for t02-takiawase.html (webstyle12, writer t: a temple / 精進料理 column; written and annotated blind from the
# spec; CC0-1.0). HTML with JSON-LD in an @graph (WebSite, WebPage, BreadcrumbList, Recipe); HowToSteps with `name`
# (a title, not annotated), `text` and `url`; the HTML body not annotated.
id: t02-takiawase
recipe: t02-takiawase.html
steps:
  - n: 1
    tasks:
      - [wash, "F:干し椎茸", "S:さっと"]
      - [marinate, "A:水", "S:一晩"]   # ? 浸す; 一晩かけて as the soak's duration; 戻す (rehydrate): not transfer (NOTES 15), no task; たっぷり not S
    dropped: [comment]                # ? 取っておく (keep): 取る in another sense, no task (webstyle11 取つて置く)
  - n: 2
    tasks:
      - [transfer, "F:高野豆腐", "U:バット"]   # 並べる
      - [pour, "A:ぬるま湯|湯"]      # かける
      - [rest, "S:十分|10分"]         # 置く with a duration (rule 11); 十分ほど is ten minutes; 戻す no task
      - [drain]                       # 絞る; 押す has no row; 水気 not coded (rule 6)
      - [cut]                         # 四つに: a size
  - n: 3
    tasks:
      - [mix, "E:鍋", "A:昆布だし", "F:戻し汁|椎茸の戻し汁"]   # ? 合わせる of two liquids in a pot; 戻し汁 typed F (webstyle11: a recipe's own liquid)
      - [heat, "C:medium"]
  - n: 4
    tasks:
      - [boil]                        # 煮立ちましたら (rule 3)
      - [add, "A:砂糖", "A:薄口醤油", "A:みりん"]
      - [add, "F:椎茸|干し椎茸", "F:高野豆腐"]
      - [cover]                       # ? 落とし蓋をする read as 蓋をする; the lid not coded
      - [simmer, "C:low", "S:二十分|20分"]   # ? 含め煮にする read as 煮含める (simmer)
  - n: 5
    excluded: comment                 # ? a mindfulness aside worded as an instruction (離れず, 耳を傾ける: no row); 煮ている間は restates the simmer of step 4 (rule 13)
  - n: 6
    tasks:
      - [cut, "F:人参"]               # 輪切りにする; 七mm厚さ: a size
      - [peel, "F:里芋"]
      - [knead, "A:塩"]               # 揉む
      - [wash]                        # ? 洗い流す (rule 4: 洗う); ぬめり, what is washed off, not coded (rule 6 by analogy)
  - n: 7
    tasks:
      - [parboil, "E:鍋", "F:人参", "F:里芋"]   # 下茹でする; 竹串が通る: a state
      - [drain, "U:ザル"]             # ザルにあげる
  - n: 8
    tasks:
      - [transfer, "F:@4|煮汁", "E:小鍋|鍋"]   # 4の煮汁 (rule 10); 一部: a quantity
      - [add, "F:人参", "F:里芋"]
      - [simmer, "S:十分|10分"]       # 煮含める
  - n: 9
    tasks:
      - [trim, "F:絹さや"]            # 筋を取る
      - [add, "A:塩", "A:熱湯"]       # 塩を入れた熱湯: a relative clause (rule 12)
      - [parboil, "A:熱湯", "S:さっと"]
      - [transfer, "A:冷水|水"]       # ? 冷水に取る: 取る into something
  - n: 10
    tasks:
      - [transfer, "U:器", "F:高野豆腐", "F:椎茸|干し椎茸", "F:人参", "F:里芋"]   # 盛り合わせる (rule 4: 盛る)
      - [serve, "F:絹さや"]
      - [pour, "F:煮汁", "S:静かに"]  # ? 張る (fill a bowl with broth) read as 注ぐ (rule 15); 静かに as S (webstyle11)
    dropped: [comment]                # 手を合わせて、いただきます (no row)
