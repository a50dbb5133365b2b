# Gold for g03-kayaku-gohan.json (webstyle9, writer g: a local government's 郷土料理 page; written and annotated blind
# from the spec; CC0-1.0). JSON-LD, HowToSteps with `position`, a short `name` (a title, not a sentence) and `text`;
# old measures 合; a rice cooker, and a 土鍋 variant as its own step.
id: g03-kayaku-gohan
recipe: g03-kayaku-gohan.json
steps:
  - n: 1
    tasks:
      - [wash, "F:米"]                # 研ぐ
      - [drain, "U:ザル"]             # ザルにあげる
      - [rest, "S:30分"]              # おく with a duration
  - n: 2
    tasks:
      - [transfer, "F:干ししいたけ", "A:水"]   # ? 水でもどす: the listed 戻す as written (as e02, g01), the water on its task
      - [cut]                         # 薄切り
      - [cut, "F:にんじん", "F:ごぼう"]   # 細切り; 2cm長さ: a size
      - [cut, "F:鶏肉|鶏もも肉"]      # parallel construction (rule 4); 1cm角: a size
  - n: 3
    tasks:
      - [pour, "F:油揚げ", "A:熱湯|湯"]   # 回しかける
      # ? 油抜きをする has no row (not 油を切る): no task
      - [cut]                         # 縦半分に
      - [cut]                         # 細切り
  - n: 4
    tasks:
      - [add, "E:炊飯器", "F:米", "A:しょうゆ", "A:酒", "A:みりん", "A:塩"]   # ? 炊飯器の内釜: 内釜 uncoded, the E word; 合わせ調味料: the group
      - [pour, "A:だし汁"]            # 2合の目盛りまで: a quantity
      - [mix, "S:軽く"]
  - n: 5
    tasks:
      - [transfer, "F:具", "F:米"]    # のせる; 米の上に: a food as destination (rule 5); 平らに: no code
      - [simmer]                      # 炊く; 混ぜずに: negated; 普通に: no code
  - n: 6
    tasks:
      # 炊き上がったら: restates the simmer just instructed (rule 13)
      - [rest, "S:10分"]              # 蒸らす
      - [mix, "T:しゃもじ", "S:さっくり"]   # 底から全体を: no code
  - n: 7
    excluded: conditional             # 土鍋で炊く場合は…
  - n: 8
    excluded: comment                 # a note on eating it cold, history
