# Gold for c2-tenshinhan.html (webstyle14, writer c: a retired 町中華 cook; written and annotated blind from the spec;
# CC0-1.0). The page carries the recipe TWICE, as minified JSON-LD in <head> and as microdata in the body (`<li
# itemprop="recipeInstructions">` steps); both say the same, word for word; the gold is the one recipe they describe
# (NOTES 3). The group header 【甘酢あん】 is its own recipeIngredient string in both.
id: c2-tenshinhan
recipe: c2-tenshinhan.html
steps:
  - n: 1
    tasks:
      - [mix, "F:かにかま|かに風味かまぼこ"]   # ? ほぐす is listed mix (section 3); 粗く of a flaking: size, not S
      - [cut, "F:長ねぎ"]             # 小口切り
  - n: 2
    tasks:
      - [add, "E:小鍋|鍋", "A:水", "A:鶏ガラスープの素", "A:醤油", "A:酢", "A:砂糖", "F:片栗粉"]   # 甘酢あんの材料: the group's members
      - [mix, "S:よく"]
      - [dissolve, "F:片栗粉"]        # 溶かす
  - n: 3
    tasks:
      - [crack, "U:ボウル", "F:卵"]   # 割りほぐす: first verb (rule 4)
      - [add, "F:かにかま|かに風味かまぼこ", "F:長ねぎ", "A:塩こしょう"]
      - [mix]
  - n: 4
    tasks:
      - [transfer, "F:ご飯", "U:丼"]  # 盛る
  - n: 5
    tasks:
      - [add, "E:フライパン", "A:サラダ油"]
      - [heat, "C:high", "S:しっかり"]
      - [pour, "F:卵液", "S:一気に"]  # 煙が出てきたら: a state; 流し入れる (rule 4)
  - n: 6
    tasks:
      - [mix, "S:大きく", "S:3〜4回"] # ? 大きく of a stir (webstyle13 NOTES 24)
      - [shape, "E:フライパン"]       # ? 形を整える; 揺する has no row, its E attaches to the next task (rule 5); 丸く: a shape
  - n: 7
    tasks:
      - [transfer, "F:ご飯"]          # のせる; ご飯の上に: a food as destination (rule 5)
    dropped: [comment]                # ? 使ってもいい: a permitted tool, 使う has no row
  - n: 8
    tasks:
      - [heat, "E:鍋|小鍋", "F:@2", "C:medium"]   # 2の鍋: the container's code plus F:@2 (rule 10)
      - [mix]                         # 混ぜながら (rule 2)
      - [boil]                        # 煮立てる
      - [pour, "F:天津飯"]            # とろみがついたら: a state; かける; 天津飯に: destination; たっぷり: not S
    dropped: [conditional]            # ? 〜たいなら…足してみな: an optional action on the reader's taste (rule 8)
