# Gold for f02-mebaru-nitsuke.html (webstyle13, writer f: an angler's / hunter's blog; written and annotated blind from
# the spec; CC0-1.0). HTML with schema.org microdata only: two `recipeInstructions` HowToSections (itemscope), each
# with an `itemprop="name"` title and `itemListElement` HowToSteps whose `itemprop="text"` is the step; steps numbered
# 1-10 across the sections (NOTES 2). Ingredients are `itemprop="recipeIngredient"` lines with the mark ★.
id: f02-mebaru-nitsuke
recipe: f02-mebaru-nitsuke.html
steps:
  - n: 1
    tasks:
      - [trim, "F:メバル", "T:包丁"]  # ? こそげ取る: こそげる has no row, read by 取る (trim); 包丁の背: the knife; 鱗 not coded
  - n: 2
    tasks:
      - [trim]                        # エラを取る
      - [cut]                         # 切り込みを入れる (webstyle12 NOTES 12)
      - [trim]                        # 内臓を取り除く
  - n: 3
    tasks:
      - [wash, "T:歯ブラシ", "A:流水"]   # ? こする has no row: its tool attaches to the wash (rule 5); 血合い not coded
      - [wipe, "T:キッチンペーパー"]
  - n: 4
    tasks:
      - [cut]                         # 切り目を入れる; 十字に: a shape
      - [cut, "F:生姜"]               # 薄切り
      - [cut, "F:ごぼう"]             # 5cm長さに切って
      - [cut]                         # 縦半分に切る
  - n: 5
    tasks:
      - [add, "E:フライパン", "A:水", "A:酒", "A:醤油", "A:みりん", "A:砂糖"]   # ★ members; 2尾並ぶ: intransitive 並ぶ, no task
      - [boil]                        # 煮立てる
  - n: 6
    tasks:
      - [add, "F:生姜"]
      - [transfer, "F:メバル"]        # 並べ入れる (rule 4)
  - n: 7
    tasks:
      - [add, "F:ごぼう"]             # すき間に: no code
      - [pour, "F:煮汁", "T:スプーン"]   # 回しかける
      - [cover, "U:アルミホイル"]     # ? 落とし蓋をする (webstyle12 NOTES 12); foil that covers is U
  - n: 8
    tasks:
      - [simmer, "C:medium", "S:10分"]
      - [pour, "F:煮汁", "F:身|メバル", "S:2〜3回"]   # ? 身にかける: 身 a destination food; 途中で: not S
  - n: 9
    tasks:
      - [cover]                       # 落とし蓋を取る (蓋を取る)
      - [heat, "C:high"]              # 強火にする
      - [simmer]                      # 煮詰める; とろみがつくまで: a state
  - n: 10
    tasks:
      - [transfer, "U:器"]
      - [pour, "F:煮汁"]              # かける
    dropped: [comment]                # boasting
