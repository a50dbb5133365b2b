# Gold for t01-kaisen-jijimi.json (webstyle8, writer t: a translated foreign-cuisine site; written and annotated blind
# from the spec; CC0-1.0). JSON-LD, recipeInstructions a list of plain strings (each string one step); group headers
# "【生地】" and "【タレ】" as ingredient strings.
id: t01-kaisen-jijimi
recipe: t01-kaisen-jijimi.json
steps:
  - n: 1
    tasks:
      # ? 解凍する has no row (webstyle7 NOTES 13): no task; its 塩水 is an A word, not carried (rule 2b)
      - [wipe, "F:シーフードミックス|シーフードミックス（冷凍）", "T:キッチンペーパー", "S:よく"]   # ? 水気を取る as 拭き取る (rule 15)
  - n: 2
    tasks:
      - [cut, "F:ニラ"]
      - [cut, "F:タマネギ"]           # ? スライスする as 薄切りにする (rule 15); 薄く: the cut's size, not S
  - n: 3
    tasks:
      - [add, "U:ボウル|ボール", "F:小麦粉", "F:片栗粉", "F:卵", "A:水", "A:塩"]   # 【生地】の材料: the group, in list order
      - [mix, "T:泡立て器"]           # ダマがないように: no code
  - n: 4
    tasks:
      - [add, "F:生地", "F:@1", "F:@2"]   # 生地に: a food (the batter of step 3) as destination (rule 5)
      - [mix, "S:ざっくり"]           # 合わせる
  - n: 5
    tasks:
      - [heat, "E:フライパン", "A:ごま油"]   # 油を熱する: one task
      - [pour, "F:生地"]              # 流し入れる
      - [transfer]                    # ? 広げる; 薄く here is the result's thickness, not S
      - [bake, "C:medium", "S:約4分|4分"]   # 底がカリッとなるまで: a state
  - n: 6
    tasks:
      - [flip, "T:フライ返し"]
      - [pour, "A:ごま油"]            # 回し入れる; 残りの, 鍋肌から: no code
      - [bake, "S:3〜4分"]
  - n: 7
    tasks:
      - [mix, "U:器", "A:醤油", "A:酢", "A:砂糖", "A:コチュカル|コチュカル（粉唐辛子）|粉唐辛子", "F:白ごま|ごま", "S:よく"]   # タレの材料: the group 【タレ】; chilli is A, sesame F
  - n: 8
    tasks:
      - [cut, "F:チヂミ"]
      - [transfer, "U:皿|お皿"]       # 盛り付ける
      - [serve, "F:タレ"]             # 添える; the recipe's own たれ is F
    dropped: [comment]                # ※ line: a warning (解凍しないで…注意)
