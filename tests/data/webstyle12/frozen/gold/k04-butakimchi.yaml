# Gold for k04-butakimchi.txt (webstyle12, writer k: a 関西弁 food blogger; written and annotated blind from the spec;
# CC0-1.0). Recipe data, steps ①…⑧; letter marks `A ` in the ingredients.
id: k04-butakimchi
recipe: k04-butakimchi.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:豚バラ|豚バラ薄切り肉"]   # a parallel construction (rule 4): one task per food
      - [cut, "F:玉ねぎ"]             # 1cm幅のくし切り: a size
      - [cut, "F:ニラ"]
    dropped: [conditional]            # 大きかったら…切っといてや: the sentence's only action depends on a judgement
  - n: 2
    tasks:
      - [mix, "U:器", "A:醤油", "A:みりん", "A:コチュジャン"]   # ? 合わせとく; A: its members; コチュジャン typed A (a seasoning paste; section 1 types 梅肉 F)
  - n: 3
    tasks:
      - [heat, "E:フライパン", "C:high", "S:ガンガンに|ガンガン"]   # ? ガンガンに: a colloquial degree adverb as S
      - [add, "A:ごま油"]             # 入れたら: the instructed add
      - [add, "F:豚バラ|豚バラ薄切り肉"]   # ? 広げて入れる: one act, the main verb (webstyle11 NOTES 17)
  - n: 4
    tasks:
      - [bake, "S:1分"]               # じゅーっと stands in the state clause (rule 11); 触らんと: a negation, no task
      - [flip]                        # 裏返したら: a temporal clause of an operation (rule 3)
      - [add, "F:玉ねぎ"]
      - [stir_fry]
  - n: 5
    tasks:
      - [add, "F:キムチ|白菜キムチ"]  # しんなりしてきたら: a state
      - [stir_fry, "S:ざっと"]        # ? 炒め合わせる; 汁ごと: no code; ざっと as S
    dropped: [comment]                # a reason and 手早くな with no verb
  - n: 6
    tasks:
      - [pour, "A:醤油", "A:みりん", "A:コチュジャン"]   # 回し入れる
      - [add, "F:ニラ"]
      - [stir_fry, "S:30秒"]
      - [heat_off]
  - n: 7
    tasks:
      - [transfer, "U:器"]            # 盛る
      - [transfer, "F:卵黄"]          # のせる; 真ん中に: no code
      - [sprinkle, "F:白ごま"]        # ふったら完成や: kept
    dropped: [comment]                # an eating tip
  - n: 8
    dropped: [conditional, comment]   # 好きな人は…してもええ (an optional action); beer
