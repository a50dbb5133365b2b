# Gold for b06-daikon-soboro-soft.html (webstyle8, writer b: a baby-food / elder-care / dietitian site; written and
# annotated blind from the spec; CC0-1.0). HTML with JSON-LD; each HowToStep has no `text`, only an itemListElement
# of HowToDirection and HowToTip items: the step's sentences are those items' texts in order (NOTES 1); a tip is
# annotated like any sentence (here all are comment or conditional). The body is not annotated.
id: b06-daikon-soboro-soft
recipe: b06-daikon-soboro-soft.html
steps:
  - n: 1
    tasks:
      - [peel, "F:大根"]              # 皮をむく; 厚めに: not S (webstyle7 NOTES 16)
      - [cut]                         # 2cm厚さのいちょう切り
      - [add, "U:耐熱容器"]           # 入れる
      - [cover, "U:ラップ", "S:ふんわり"]   # ? ラップをかける as ラップをする (webstyle7 NOTES 11a); ふんわり S (NOTES 16)
      - [microwave, "E:電子レンジ", "S:5分"]   # （600W）: an aside
    dropped: [comment]                # the HowToTip: 〜と、時短になります
  - n: 2
    tasks:
      - [add, "E:鍋", "A:だし汁|だし", "A:砂糖", "A:みりん"]
      - [boil, "C:medium"]            # 煮立てる
      - [add, "F:鶏ひき肉"]
      - [mix, "T:菜箸", "S:よく"]     # ほぐす
    dropped: [conditional]            # ? アクが出たら取り除きます: hangs on what is seen (webstyle7 NOTES 5)
  - n: 3
    tasks:
      - [add, "E:鍋", "F:@2", "F:@1|大根"]   # 2の鍋: the container plus F:@2; 1の大根: one code (rule 10)
      - [cover]                       # 落としぶたをする (webstyle7 NOTES 11a)
      - [simmer, "C:low", "S:20分"]
      - [add, "A:しょうゆ"]
      - [simmer, "S:10分"]            # さらに10分…煮ます; 舌でつぶせるくらい…なるまで: a state
    dropped: [comment]                # the HowToTip: a guide (〜が目安です)
  - n: 4
    tasks:
      - [mix, "F:片栗粉", "A:水"]     # 溶く
      - [pour]                        # 回し入れる; とろみをつける: no row
      - [heat_off]
      - [add, "F:しょうが汁"]         # juices are F
      - [transfer, "U:器"]            # 盛る
  - n: 5
    tasks:
      - [crush, "F:大根", "T:スプーン"]   # つぶす; 食べやすく: not S
      - [mix, "F:煮汁"]               # からめる; 提供する has no row
    dropped: [conditional]            # ? the HowToTip: 〜方は…してください, an option on a judgement
