# Gold for n05-mail-gratin.html (webstyle13, writer n: email newsletters and voice-assistant readouts; written and
# annotated blind from the spec; CC0-1.0). A newsletter back-number page with schema.org microdata only: one
# <p itemprop="recipeInstructions"> per step, the step number 「1. 」 inside the text (NOTES 2) and <br> line breaks
# inside steps (a sentence end, rule 1); each ingredient a <span itemprop="recipeIngredient"> inside an <li>. The mail's
# header, PR line and footer sit outside the Recipe and are not annotated.
id: n05-mail-gratin
recipe: n05-mail-gratin.html
steps:
  - n: 1
    tasks:
      - [cut, "F:鶏肉|鶏もも肉"]      # 一口大: a size
      - [sprinkle, "A:塩・こしょう"]  # one code (webstyle12 NOTES 21)
      - [cut, "F:玉ねぎ"]             # 薄切り (elided verb)
      - [cut, "F:マッシュルーム"]
  - n: 2
    tasks:
      - [add, "A:塩", "A:湯"]         # 塩を入れた湯 (rule 12)
      - [parboil, "F:マカロニ", "A:湯"]   # ? the topic マカロニは coded on the parboil, the first task of its own clause; 1分短く: not a duration (NOTES 16)
      - [drain, "U:ザル"]
  - n: 3
    tasks:
      - [dissolve, "E:フライパン", "A:バター"]   # 溶かす; 10g: a quantity
      - [stir_fry, "F:鶏肉|鶏もも肉", "C:medium"]
      - [add, "F:玉ねぎ", "F:マッシュルーム"]   # 色が変わったら: a state
      - [stir_fry]                    # しんなりするまで: a state
  - n: 4
    tasks:
      - [add, "A:バター"]             # 残りの: not S
      - [dissolve]
      - [sprinkle, "F:薄力粉"]        # 振り入れる (rule 4)
      - [stir_fry, "S:1分"]           # 粉っぽさがなくなるまで: a state
  - n: 5
    tasks:
      - [add, "F:牛乳", "S:3回"]      # ? 3回に分けて: a count (rule 7)
      - [mix, "T:木べら", "S:よく"]   # そのつど: not S
  - n: 6
    tasks:
      - [add, "A:コンソメ|コンソメ（顆粒）", "F:マカロニ"]
      - [simmer, "C:low", "S:3分"]    # とろみがつくまで: a state
      - [season, "A:塩・こしょう"]
  - n: 7
    tasks:
      - [heat, "E:オーブン", "C:preheat", "S:220℃"]
      - [spread, "U:グラタン皿", "A:バター"]   # （分量外）: an aside, no code
      - [pour, "F:@6"]                # 流し入れる
  - n: 8
    tasks:
      - [sprinkle, "F:チーズ|ピザ用チーズ", "F:パン粉"]   # 散らす
      - [bake, "E:オーブン", "S:220℃", "S:12分"]   # 焼き色がつくまで: a state
  - n: 9
    tasks:
      - [transfer, "T:ミトン"]        # ? 取り出す with oven mitts typed T (a hand tool that holds); a reason (熱いので) inside the sentence
