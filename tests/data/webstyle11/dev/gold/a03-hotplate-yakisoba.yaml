# Gold for a03-hotplate-yakisoba.txt (webstyle11, writer a: an appliance maker's recipe page for a hot plate; written
# and annotated blind from the spec; CC0-1.0). Temperature dial lines.
id: a03-hotplate-yakisoba
recipe: a03-hotplate-yakisoba.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:キャベツ"]
      - [cut, "F:にんじん"]
      - [wash, "F:もやし", "S:さっと"]
      - [drain]
  - n: 2
    tasks:
      - [heat, "E:ホットプレート", "E:平面プレート", "C:preheat", "S:200℃", "S:5分"]   # ? セットする and つまみを合わせる have no row: their words attach to the preheat (rule 5); the plate typed E
  - n: 3
    tasks:
      - [add, "A:サラダ油"]           # 油をひく; 半量: a quantity
      - [stir_fry, "F:豚肉|豚こま切れ肉"]
      - [add, "F:にんじん", "F:キャベツ", "F:もやし"]   # 肉の色が変わったら: a state
      - [stir_fry]
      - [transfer, "E:プレート|ホットプレート"]   # ? 寄せる to the plate's edge
  - n: 4
    tasks:
      - [add, "A:油|サラダ油"]        # ひく; あいたところに: no code
      - [transfer, "F:麺|蒸し中華麺"] # のせる
      - [pour, "A:水"]                # 回しかける
      - [mix]                         # ほぐす
  - n: 5
    tasks:
      - [mix, "F:野菜"]               # 合わせる; ? 麺がほぐれたら restates the ほぐす just instructed (rule 13): no task
      - [sprinkle, "A:粉末ソース|付属の粉末ソース"]
      - [stir_fry]                    # 炒め合わせる
  - n: 6
    tasks:
      - [sprinkle, "F:青のり"]        # つまみを「保温」に下げる has no row
    dropped: [conditional]            # 紅しょうがはお好みで
  - n: 7
    excluded: comment                 # a warning (取り分ける has no row)
