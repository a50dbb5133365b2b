# Gold for t07-tuna-peperoncino.txt (webstyle4, writer t: terse; written and annotated blind from the spec; CC0-1.0).
id: t07-tuna-peperoncino
recipe: t07-tuna-peperoncino.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:キャベツ"]
      - [cut, "F:にんにく"]        # elided verb, parallel construction (rule 4)
      - [trim, "A:赤唐辛子"]       # chilli is A (section 1); the seeds are not coded
      - [cut]
      - [drain, "F:ツナ|ツナ缶"]   # what drain removes (油) is not coded (rule 6)
  - n: 2
    tasks:
      - [boil, "E:鍋", "A:湯"]     # 2L and 大さじ1 are quantities
      - [add, "A:塩"]
      - [add, "F:スパゲッティ"]
      - [parboil]
  - n: 3
    tasks:
      - [add, "E:フライパン", "A:オリーブオイル", "F:にんにく", "A:赤唐辛子"]
      - [heat, "C:low"]
  - n: 4
    tasks:
      # the golden-brown clause is a state clause
      - [add, "F:ツナ|ツナ缶"]
      - [stir_fry]
  - n: 5
    tasks:
      - [add, "F:ゆで汁"]          # the recipe's own cooking water: F
      # shaking the pan (ゆする) and emulsifying (乳化させる) are not in the table: no task, and the pan has no later task in the sentence
  - n: 6
    tasks:
      - [drain, "F:スパゲッティ"]  # 湯 is what drain removes
      - [add]
      - [add, "F:キャベツ"]
      - [stir_fry, "S:1分"]
  - n: 7
    tasks:
      - [pour, "A:しょうゆ"]
      - [season, "A:塩"]
      - [transfer, "U:器"]
