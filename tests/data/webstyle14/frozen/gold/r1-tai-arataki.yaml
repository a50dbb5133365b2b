# Gold for r1-tai-arataki.html (webstyle14, writer r: a 割烹 head chef's kitchen notes; written and annotated blind from
# the spec; CC0-1.0). JSON-LD Recipe with a `video` VideoObject whose `transcript` tells the method differently (15〜20分,
# 氷水, 10分少々, an order of seasoning): the gold is recipeInstructions only; the transcript is not a step (NOTES 8).
# HowToSteps `name`/`text`: the name is a title, not annotated.
id: r1-tai-arataki
recipe: r1-tai-arataki.html
steps:
  - n: 1
    tasks:
      - [cut, "F:あら|鯛のあら"]      # 切り分ける (rule 4)
      - [sprinkle, "A:塩"]            # 全体に: not a code
      - [rest, "S:20分"]              # 置く for a time (rule 11)
  - n: 2
    tasks:
      - [add, "U:ボウル"]
      - [pour, "A:熱湯"]              # 回しかける
      - [transfer, "A:冷水"]          # ? 表面が白くなったら: a state; 冷水に取る: 取る into something; すぐ: not S
    dropped: [comment]                # 注: a reason
  - n: 3
    tasks:
      - [wash, "A:冷水", "S:丁寧に"]  # ? 洗い落とす (rule 4: wash); 冷水の中で: the water as the place; 鱗と血合い: what is washed off, not coded
      - [wipe]                        # 水気を拭く
  - n: 4
    tasks:
      - [peel, "F:ごぼう"]            # ? 皮をこそげる: no row; the same sense as 皮を剥く (rule 15)
      - [cut]                         # 5cm長さに切り
      - [cut]                         # ? 縦四つ割りにする: a cut (割る is crack, plainly another sense)
      - [marinate, "A:水"]            # さらす
  - n: 5
    tasks:
      - [cut, "F:生姜"]               # 皮付きのまま: a state, not a code
  - n: 6
    tasks:
      - [transfer, "E:鍋", "F:あら|鯛のあら"]   # 並べる; 皮目を上にして: no row
      - [add, "F:ごぼう", "F:生姜", "A:酒", "A:水", "A:砂糖", "A:みりん", "A:濃口醤油"]   # ★ members
      - [heat, "C:high"]              # 火にかける
  - n: 7
    tasks:
      - [boil]                        # 煮立ったら (rule 3)
      - [skim]                        # アクを取り
      - [cover]                       # 落とし蓋をする
      - [simmer, "C:medium", "S:12分"]   # 炊く (listed simmer)
  - n: 8
    tasks:
      - [cover]                       # ? 落とし蓋を外す: 外す is listed trim, but of a lid it means 蓋を取る (rule 15)
      - [add, "A:たまり醤油"]
      - [pour, "F:煮汁", "T:玉杓子|お玉"]   # 回しかけながら (rule 2); 玉杓子 is an お玉
      - [simmer]                      # 煮詰める; 照りが出るまで: a state
  - n: 9
    tasks:
      - [transfer, "U:器"]
      - [pour, "F:煮汁"]              # かける
      - [transfer, "F:木の芽"]        # ? 天に盛る: 盛る (transfer); a fresh herb is F
