# Gold for c7-chukadon.txt (webstyle14, writer c: a retired 町中華 cook; written and annotated blind from the spec;
# CC0-1.0). Recipe data, `1.`; group ＜あん＞ named 「あんの材料」 (step 3) and 「あん」 (step 6).
id: c7-chukadon
recipe: c7-chukadon.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:白菜"]               # ? 芯と葉に分け: 分ける of a food into parts, read as cut (小房に分ける, section 3)
      - [cut, "F:芯|白菜の芯|白菜"]   # parallel construction (rule 4)
      - [cut, "F:葉|白菜の葉|白菜"]
      - [cut, "F:にんじん"]           # 短冊切り
  - n: 2
    tasks:
      - [trim, "F:えび|むきえび"]     # 背ワタを取り
      - [knead, "F:片栗粉"]           # もみ込んで; 少々（分量外）: a quantity and a bracketed aside
      - [wash, "A:水"]
  - n: 3
    tasks:
      - [mix, "U:ボウル", "A:水", "A:鶏ガラスープの素", "A:オイスターソース", "A:醤油", "F:片栗粉"]   # あんの材料: the group's members
  - n: 4
    tasks:
      - [heat, "E:中華鍋", "A:サラダ油", "C:high"]
      - [stir_fry, "F:豚肉|豚こま切れ肉", "F:えび|むきえび"]
  - n: 5
    tasks:
      - [add, "F:白菜の芯|白菜|芯", "F:にんじん"]   # 肉の色が変わったら: a state
      - [stir_fry, "E:鍋", "S:1分"]   # ? 鍋を振りながら: 振る plainly another sense (no task); its E attaches to the next task (rule 5)
  - n: 6
    tasks:
      - [add, "F:白菜の葉|白菜|葉", "F:うずらの卵|うずらの卵（水煮）"]
      - [stir_fry, "S:さっと"]
      - [mix, "A:水", "A:鶏ガラスープの素", "A:オイスターソース", "A:醤油", "F:片栗粉"]   # ? あん: the group's name stands for its members (webstyle13 NOTES 4); もう一度: not S
      - [pour]                        # 回し入れる
  - n: 7
    tasks:
      - [mix, "S:絶えず"]             # ? 絶えず: an adverb of manner (as 時々)
      - [boil]                        # 煮立てる
      - [pour, "F:ご飯"]              # とろみがついたら: a state; かける; ご飯に: destination
