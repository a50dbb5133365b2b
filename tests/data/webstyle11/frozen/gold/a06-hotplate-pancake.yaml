# Gold for a06-hotplate-pancake.json (webstyle11, writer a: an appliance maker's recipe page for a hot plate; written
# and annotated blind from the spec; CC0-1.0). JSON-LD, HowToSteps with `name` (a title: not annotated) and `text`.
id: a06-hotplate-pancake
recipe: a06-hotplate-pancake.json
steps:
  - n: 1
    tasks:
      - [add, "U:ボウル", "F:卵", "F:牛乳"]
      - [mix, "T:泡立て器", "S:よく"]
      - [add, "F:ホットケーキミックス"]
      - [mix, "S:さっくり"]
  - n: 2
    tasks:
      - [heat, "E:ホットプレート", "C:preheat", "S:160℃", "S:3分"]   # ? 設定する has no row: its words attach to the preheat; 約: not coded
  - n: 3
    tasks:
      - [rest, "E:プレート|ホットプレート", "T:キッチンペーパー", "A:油|サラダ油"]   # ? なじませる of oil over the plate: the listed rest as written (webstyle10 NOTES 10); 薄く not S
  - n: 4
    tasks:
      - [pour, "F:生地", "T:お玉", "S:静かに"]   # 流し入れる; ? 静かに an adverb of manner (S); 高い位置から: no code
    dropped: [comment]                # a capacity note (焼ける, potential)
  - n: 5
    tasks:
      - [flip, "T:フライ返し"]        # 泡が出てきたら: a state
  - n: 6
    tasks:
      - [cover]
      - [bake, "S:2分"]               # the skewer check inside the sentence gives no task (webstyle10 NOTES 7)
  - n: 7
    tasks:
      - [transfer, "U:皿"]            # 取る into a dish; ? 焼き上がったら and 焼けたものから restate the bake (rule 13); 切り替える has no row
  - n: 8
    tasks:
      - [transfer, "A:バター"]        # のせる
      - [pour, "A:メープルシロップ"]  # かける; いただく has no row
  - n: 9
    excluded: comment                 # care of the plate; negated
