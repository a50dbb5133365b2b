# Gold for f06-taimeshi.html (webstyle13, writer f: an angler's / hunter's blog; written and annotated blind from the
# spec; CC0-1.0). HTML with one JSON-LD Recipe; recipeIngredient holds group headers as their own strings (「【A】」,
# 「【仕上げ】」, NOTES 4); HowToSteps `text`.
id: f06-taimeshi
recipe: f06-taimeshi.html
steps:
  - n: 1
    tasks:
      - [trim, "F:鯛|真鯛"]           # 鱗を取る; the part removed not coded
      - [trim]                        # エラと内臓を取り除く
      - [wash, "A:流水", "S:きれいに"]   # ? きれいに as S (manner, like 丁寧に)
  - n: 2
    tasks:
      - [cut]                         # ? 三枚におろす: filleting, plainly not grate's おろす (NOTES 11)
      - [trim]                        # ? すき取る: すく has no row, read by 取る (trim)
    dropped: [comment]                # 取っておく (keep): no row (webstyle12 NOTES 6)
  - n: 3
    tasks:
      - [sprinkle, "F:身|鯛|真鯛", "A:塩"]   # 身の両面に: a destination food
      - [rest, "S:20分"]
      - [wipe, "T:キッチンペーパー"]
  - n: 4
    tasks:
      - [wash, "F:米"]                # 研ぐ
      - [drain, "U:ザル"]             # ザルにあげる
      - [rest, "S:30分"]
  - n: 5
    tasks:
      - [bake, "E:魚焼きグリル", "F:身|鯛|真鯛"]   # 焼き、焼き色をつける: one bake (rule 2a); 皮目から: no code
  - n: 6
    tasks:
      - [add, "E:土鍋", "F:米", "A:水", "A:酒", "A:薄口醤油", "A:塩"]   # A members
      - [mix, "S:軽く"]
      - [transfer, "F:昆布"]          # のせる; kombu as the food (webstyle12 NOTES 21)
      - [bake, "F:鯛|真鯛"]           # ? 焼いた鯛: a relative clause of a bake not just instructed (rule 13)
      - [transfer, "F:鯛|真鯛"]
  - n: 7
    tasks:
      - [cover]
      - [heat, "C:medium"]            # 中火にかける
      - [boil]                        # 沸騰したら
      - [heat, "C:low"]
      - [simmer, "S:15分"]            # 炊く
  - n: 8
    tasks:
      - [heat_off]
      - [rest, "S:10分"]              # 蒸らす
  - n: 9
    tasks:
      - [transfer, "F:鯛|真鯛", "F:昆布"]   # 取り出す
      - [trim]                        # 除く; 皮と小骨 not coded
      - [mix, "F:身|鯛|真鯛"]         # ? ほぐす of flaking fish, as written (mix)
  - n: 10
    tasks:
      - [transfer, "F:身|鯛|真鯛", "E:土鍋"]   # ? 戻す to the pot, as written (transfer)
      - [mix, "S:さっくり"]
      - [transfer, "U:茶碗"]          # ? よそう (webstyle12 NOTES 12)
      - [sprinkle, "F:三つ葉"]        # 散らす; a fresh herb is F
    dropped: [comment]
