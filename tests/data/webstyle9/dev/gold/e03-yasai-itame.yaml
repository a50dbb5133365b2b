# Gold for e03-yasai-itame.json (webstyle9, writer e: a school 家庭科 調理実習 handout; written and annotated blind
# from the spec; CC0-1.0). JSON-LD, HowToSteps with a `name` 「手順n …」 (a title, not a sentence, webstyle8 NOTES 1)
# beside the `text`; the group header "【合わせ調味料】" as an ingredient string.
id: e03-yasai-itame
recipe: e03-yasai-itame.json
steps:
  - n: 1
    tasks:
      - [wash, "F:野菜"]
      - [cut, "F:キャベツ"]           # 3cm角のざく切り: a shape
      - [cut, "F:にんじん"]           # 短冊切り, the verb shared (rule 4)
      - [trim, "F:ピーマン"]          # へたと種を取る
      - [cut]                         # 細切りにする; the topic written once
  - n: 2
    tasks:
      - [cut, "F:豚肉|豚こま切れ肉"]  # 食べやすい大きさ: a size
      # ? 肉を切ったまな板: a relative clause restating the cut just instructed (rules 2a, 13): no task, the head nouns on wash
      - [wash, "U:まな板", "T:包丁"]  # ? a safety rule worded as an instruction, kept (an action); 洗剤で: no code
  - n: 3
    tasks:
      - [add, "U:ボウル", "A:しょうゆ", "A:酒", "A:砂糖", "A:塩", "A:こしょう"]   # 合わせ調味料の材料: the group
      - [mix]                         # 〜ておく
  - n: 4
    tasks:
      - [heat, "E:フライパン", "C:medium"]
      - [add, "A:油|サラダ油"]        # 油をひく
      - [add, "F:豚肉|豚こま切れ肉"]
      - [stir_fry]                    # 色が変わるまで: a state
  - n: 5
    tasks:
      - [add, "F:にんじん", "F:キャベツ", "F:ピーマン", "F:もやし"]   # 〜の順に
      - [heat, "C:high"]              # 強火にする
      - [stir_fry, "T:木べら", "S:手早く"]   # ? 手早く as S
    dropped: [comment]                # a reason (〜ので最後に入れる)
  - n: 6
    tasks:
      - [pour, "F:@3|調味料"]         # ? 3の調味料: a reference naming a food (rule 10); typed F as an intermediate product
      - [stir_fry]                    # 炒め合わせる; 全体を: no code
      - [heat_off]
  - n: 7
    tasks:
      - [transfer, "U:皿"]            # 4枚の, 等分に: quantities
    dropped: [comment]                # ? フライパンは冷めてから洗う: after the meal, a cleaning note (webstyle8 NOTES 4)
