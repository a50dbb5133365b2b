# Gold for g03-gyoza.html (webstyle12, writer g: an AI chatbot's answer posted on a recipe site; written and annotated
# blind from the spec; CC0-1.0). HTML with JSON-LD; recipeInstructions as HowToSections (their `name` a title, not
# annotated) holding HowToSteps, numbered from 1 across the sections; ★ marks in recipeIngredient strings.
id: g03-gyoza
recipe: g03-gyoza.html
steps:
  - n: 1
    tasks:
      - [cut, "F:キャベツ"]           # みじん切りにする
      - [sprinkle, "A:塩"]            # 少々: a quantity
      - [rest, "S:5分"]               # 置く with a duration (rule 11)
      - [wrap, "T:キッチンペーパー"]  # 包む; しんなりしたら: a state
      - [drain, "S:しっかり"]         # 絞る
  - n: 2
    tasks:
      - [cut, "F:ニラ"]               # 刻む
  - n: 3
    tasks:
      - [add, "U:ボウル", "F:豚ひき肉", "A:醤油", "A:酒", "A:ごま油", "A:鶏ガラスープの素"]   # ★の調味料: the ★ members in list order
      - [knead, "S:よく"]             # 練り混ぜる (rule 4); 手で: a body part; 粘りが出るまで: a state
  - n: 4
    tasks:
      - [add, "F:@1|キャベツ", "F:@1|ニラ"]   # 1のキャベツとニラ: a reference introducing a list applies to each food (rule 10)
      - [mix, "S:さっくりと|さっくり"]   # 混ぜ合わせる
    dropped: [comment]                # 💡コツ
  - n: 5
    tasks:
      - [transfer, "F:餃子の皮", "F:餡"]   # のせる; 皮の中央に: a food as destination (rule 5); 小さじ山盛り1杯: a quantity; 水をつける: つける has no row
  - n: 6
    tasks:
      - [wrap]                        # ? ひだを寄せながら (pleating): 寄せる in another sense, no task; 折りたたむ has no row
      - [wrap]                        # 残りも同様に包みましょう: the step's instruction; 同様に not S
  - n: 7
    tasks:
      - [add, "E:フライパン", "A:サラダ油"]
      - [heat, "C:medium"]
      - [transfer, "F:餃子"]          # 並べる
  - n: 8
    tasks:
      - [pour, "A:水"]                # 回し入れる; 焼き色がついたら: a state
      - [cover]                       # すぐに not S
      - [bake, "C:medium", "S:4〜5分"]   # ? 強めの中火 as medium (section 3 names 弱めの中火); 蒸し焼きにする
  - n: 9
    tasks:
      - [cover]                       # 蓋を取る; 水分がなくなったら: a state
      - [pour, "A:ごま油|ごま油（仕上げ用）"]   # 回しかける
      - [bake, "S:1分"]
  - n: 10
    tasks:
      - [flip, "E:フライパン", "U:皿"]   # ? かぶせる has no row: its E and U words attach to the next task (rule 5)
      - [transfer]                    # 盛り付ける
  - n: 11
    excluded: comment                 # ? a safety disclaimer in the 注意事項 section, as a ※ note (webstyle11 NOTES 6); a warning
