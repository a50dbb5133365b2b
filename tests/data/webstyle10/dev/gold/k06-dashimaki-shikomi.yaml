# Gold for k06-dashimaki-shikomi.json (webstyle10, writer k: a 割烹's prep card; written and annotated blind from the
# spec; CC0-1.0). JSON-LD, HowToSteps with `text` and, for some, a short `name` (a title, not a sentence).
id: k06-dashimaki-shikomi
recipe: k06-dashimaki-shikomi.json
steps:
  - n: 1
    tasks:
      - [crack, "U:ボウル", "F:卵"]   # 割り入れる (rule 4)
      - [mix, "T:菜箸"]               # 溶きほぐす; 白身を切るように: a manner clause, no cut (webstyle9 NOTES 12)
    dropped: [comment]                # a warning
  - n: 2
    tasks:
      - [add, "A:だし", "A:薄口しょうゆ", "A:みりん", "A:塩"]
      - [mix]
      - [drain, "U:シノワ"]           # ? 漉す; シノワ (a conical strainer) typed U like ザル
  - n: 3
    tasks:
      - [heat, "E:卵焼き器", "C:medium"]   # ? 卵焼き器 typed E (webstyle9 NOTES 16)
      - [spread, "T:キッチンペーパー", "A:油|サラダ油"]   # 塗る; 薄く: not S
  - n: 4
    tasks:
      - [pour, "F:卵液", "T:お玉"]    # 流し入れる; お玉1杯: a quantity
      - [transfer]                    # ? 広げる of the egg in the pan: the listed transfer row
  - n: 5
    tasks:
      - [wrap]                        # 巻く; 半熟になったら: a state; 奥から手前に: no code
      - [transfer]                    # 寄せる
  - n: 6
    tasks:
      - [spread, "A:油|サラダ油"]
      - [pour, "F:卵液"]              # 流す
      - [wrap, "F:卵"]                # ? 巻いた卵: a relative clause, another operation (pour) in between, a task again (rule 12; webstyle9 NOTES 13)
      - [pour, "F:卵"]                # 流し込む (rule 4: the first verb); 卵の下に: a food as destination (rule 5)
    dropped: [comment]                # ? 繰り返す has no row (webstyle9 NOTES 12)
  - n: 7
    tasks:
      - [transfer, "U:巻きす"]        # 取る into something; ? 巻きす typed U (webstyle9 NOTES 16)
      - [shape]                       # 形を整える
      - [rest, "S:5分"]               # 置く with a duration (rule 11)
  - n: 8
    tasks:
      # ? 粗熱が取れたら: restates the rest (5分置く) just instructed, across the step boundary (rule 13): no task
      - [cut]                         # 8切れ: a size
      - [transfer, "U:バット"]        # 並べる
      - [cover, "U:ラップ"]           # ? ラップをする; the sheet that covers coded U (section 1)
      # 冷蔵庫で保管し、…使い切ること: 保管する and 使い切る have no row; 冷蔵庫 has no later task in the sentence
