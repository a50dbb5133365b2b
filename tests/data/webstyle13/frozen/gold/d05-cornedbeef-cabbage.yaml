# Gold for d05-cornedbeef-cabbage.html (webstyle13, writer d: 防災 / 非常食 pages; written and annotated blind from the
# spec; CC0-1.0). HTML with one minified JSON-LD Recipe; recipeIngredient strings with the amount in brackets
# 「キャベツ（1/4個）」 (no white space: the whole string is the name, NOTES 3); HowToSteps `text`. The HTML table and body
# are not annotated.
id: d05-cornedbeef-cabbage
recipe: d05-cornedbeef-cabbage.html
steps:
  - n: 1
    tasks:
      - [trim, "F:キャベツ|キャベツ（1/4個）"]   # 芯を取り除く; 芯 not coded (NOTES 14)
      - [cut]                         # ちぎる; 手で: no code; 一口大: a size
    dropped: [comment]
  - n: 2
    tasks:
      - [mix, "F:コンビーフ|コンビーフ缶|コンビーフ缶（1缶・80g）", "U:缶"]   # ? ほぐす; 出す has no row, its 缶から attaches to the next task (rule 5); the can typed U
  - n: 3
    tasks:
      - [add, "E:フライパン", "A:ごま油|ごま油（大さじ1）"]
      - [heat, "E:カセットコンロ", "C:medium"]
  - n: 4
    tasks:
      - [add, "F:キャベツ|キャベツ（1/4個）"]
      - [stir_fry, "S:2分"]
      - [add, "F:コンビーフ|コンビーフ缶|コンビーフ缶（1缶・80g）"]   # しんなりしてきたら: a state
      - [stir_fry]                    # 炒め合わせる
  - n: 5
    tasks:
      - [pour, "A:醤油|醤油（小さじ1）"]   # 回しかける
      - [sprinkle, "A:黒こしょう|黒こしょう（少々）"]
  - n: 6
    tasks:
      - [heat_off]
      - [transfer, "U:器"]
    dropped: [comment]                # ※ a tip (〜ば…済みます)
  - n: 7
    excluded: comment                 # ※ 停電 advice, stockpiling
