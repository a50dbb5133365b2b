# Gold for m2-ninjin-shirishiri.html (webstyle14, writer m: a 作り置き / meal-prep blogger; written and annotated blind
# from the spec; CC0-1.0). Minified JSON-LD whose recipeIngredient and step strings hold HTML entities (&nbsp; between
# name and amount, &#65288;/&#65289; for （）, &frac12;, &quot;): decoded before reading (NOTES 6); a NutritionInformation
# with PFC values (not annotated).
id: m2-ninjin-shirishiri
recipe: m2-ninjin-shirishiri.html
steps:
  - n: 1
    tasks:
      - [peel, "F:にんじん"]          # 皮をむき
      - [cut, "T:スライサー"]         # ? a slicer is a hand tool (T); 細切り
    dropped: [comment]                # ? あれば…なければ…でもOK: advice on tools, no instruction of its own (rule 8)
  - n: 2
    tasks:
      - [drain, "F:ツナ缶|ツナ缶（オイル漬け）|ツナ", "S:軽く"]   # 油を切る (rule 6: the oil is not coded)
  - n: 3
    tasks:
      - [crack, "F:卵", "U:ボウル"]   # 割りほぐす (rule 4)
  - n: 4
    tasks:
      - [heat, "E:フライパン", "A:ごま油", "C:medium"]
      - [add, "F:にんじん"]
      - [stir_fry, "S:3分"]           # 3分ほど; しんなりするまで: a state
  - n: 5
    tasks:
      - [add, "F:ツナ|ツナ缶|ツナ缶（オイル漬け）", "A:醤油", "A:顆粒だし", "A:塩"]
      - [stir_fry]                    # 炒め合わせる
  - n: 6
    tasks:
      - [pour, "F:溶き卵|卵"]         # 回し入れる
      - [mix, "T:菜箸", "S:大きく"]   # ? 混ぜながら (rule 2); 大きく of a stir (webstyle13 NOTES 24)
      - [heat, "F:卵"]                # 火を通す (listed heat); 卵に: the food as destination
  - n: 7
    tasks:
      - [heat_off]
      - [sprinkle, "F:ごま|白いりごま"]   # ふる; sesame is F (section 1)
      - [transfer, "U:バット"]        # 広げる
      - [rest]                        # 冷ます
  - n: 8
    tasks:
      - [transfer, "U:保存容器"]      # ? 粗熱が取れたら restates the 冷ます just before (rule 13): no task
    dropped: [comment, comment]       # a plug and the PFC line
