# Gold for g01-nishime.html (webstyle9, writer g: a local government's 郷土料理 page; written and annotated blind from
# the spec; CC0-1.0). HTML with JSON-LD in an @graph (GovernmentOrganization, WebPage, Recipe); three HowToSections
# (下ごしらえ, 煮る, 保存), steps numbered 1…11 across them; "【調味料】" as an ingredient string.
id: g01-nishime
recipe: g01-nishime.html
steps:
  - n: 1
    tasks:
      - [wash, "F:干ししいたけ", "S:さっと"]
      - [marinate, "A:水|水（もどし用）", "S:一晩"]   # つける; 分量の: no code
      - [transfer]                    # ? もどす (rehydrate): the listed 戻す as written (as e02)
    dropped: [comment]                # ? もどし汁はとっておく: 取っておく (keep aside) is neither 取る into something nor a trim (as webstyle8's だしを取る)
  - n: 2
    tasks:
      # ? 皮をこそげる has no row (webstyle8 NOTES 13); the topic ごぼう goes to the first task
      - [cut, "F:ごぼう"]             # 乱切り
      - [marinate, "A:水"]            # さらす
      - [cut, "F:にんじん"]
      - [peel, "F:れんこん"]
      - [cut]                         # 半月切り; 1cm厚さ: a size
      - [marinate, "A:酢水"]          # ? 酢水 (vinegar water) typed A
  - n: 3
    tasks:
      - [peel, "F:里いも"]
      - [knead, "A:塩"]               # 塩でもむ
      - [wash]                        # 洗い流す (rule 4); ぬめり: what is removed
  - n: 4
    tasks:
      - [cut, "F:こんにゃく", "T:スプーン"]   # ちぎる; ひと口大: a size
      - [parboil]                     # 下ゆでする; アクを抜く: no row (webstyle8 NOTES 13)
  - n: 5
    tasks:
      - [cut, "F:鶏肉|鶏もも肉"]
      - [trim, "F:絹さや"]            # 筋を取る
      - [parboil, "A:塩"]             # ? 塩ゆでする: the salt coded (as 塩もみ)
      - [cut]                         # 斜め半分: a shape
  - n: 6
    tasks:
      - [heat, "E:鍋", "A:油|サラダ油"]   # 油を熱する
      - [stir_fry, "F:鶏肉|鶏もも肉"]
      # 色が変わったら: a state
      - [add, "F:ごぼう", "F:にんじん", "F:れんこん", "F:こんにゃく"]
      - [stir_fry]                    # 炒め合わせる
  - n: 7
    tasks:
      - [pour, "A:だし汁", "F:もどし汁|しいたけのもどし汁"]   # ? the recipe's own soaking liquid typed F (as 煮汁, 漬け汁); 1/2カップ: a quantity
      - [add, "F:しいたけ|干ししいたけ", "F:里いも"]
  - n: 8
    tasks:
      - [boil]                        # 煮立ったら
      - [skim]
      - [add, "A:砂糖", "A:みりん", "A:しょうゆ", "A:酒"]   # 調味料: the group 【調味料】 by its name
      - [cover]                       # 落としぶたをする
      - [simmer, "C:medium", "S:20分"]   # 弱めの中火 is medium; ほど dropped
  - n: 9
    tasks:
      - [cover]                       # 落としぶたを取る (蓋を取る)
      # ? 鍋をゆする has no row: its E and S words attach to the next task (rule 5)
      - [simmer, "E:鍋", "S:ときどき|時々"]   # 煮つめる; 煮汁が少なくなるまで: a state
      - [heat_off]
      - [rest]                        # 冷ます; 味をふくませる: no row
  - n: 10
    tasks:
      - [transfer, "U:器"]
      - [sprinkle, "F:絹さや"]        # 散らす
  - n: 11
    excluded: comment                 # ? a storage note (webstyle8 NOTES 4), though it names 冷めたら and 移す
