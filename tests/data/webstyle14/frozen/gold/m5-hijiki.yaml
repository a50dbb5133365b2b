# Gold for m5-hijiki.txt (webstyle14, writer m: a 作り置き / meal-prep blogger; written and annotated blind from the
# spec; CC0-1.0). Recipe data, `1.`, mark ＊; a PFC line in the description (not annotated).
id: m5-hijiki
recipe: m5-hijiki.txt
steps:
  - n: 1
    tasks:
      - [marinate, "F:ひじき|乾燥芽ひじき", "A:水", "S:20分"]   # 浸す; 戻す (rehydrate): no row
      - [drain, "U:ザル"]             # ザルにあける (section 3)
      - [wash, "S:さっと"]
      - [drain]                       # 水気を切る
    dropped: [not-procedure]          # the step title 「ひじきを戻す」 fused by an ideographic space (rule 9)
  - n: 2
    tasks:
      - [cut, "F:にんじん"]
      - [pour, "F:油揚げ", "A:熱湯"]  # ? 熱湯をかけて: pour; the topic 油揚げ is where it goes; 油抜き: no row
      - [cut]                         # 縦半分に切って
      - [cut]                         # 細切りにする
  - n: 3
    tasks:
      - [heat, "E:鍋", "A:ごま油", "C:medium"]
      - [stir_fry, "F:にんじん", "S:1分"]
      - [add, "F:ひじき|乾燥芽ひじき", "F:油揚げ", "F:大豆|大豆水煮"]
      - [stir_fry]                    # 全体に油が回るまで: a state
    dropped: [not-procedure]          # the step title 「炒める」 (rule 9)
  - n: 4
    tasks:
      - [add, "A:だし", "A:醤油", "A:みりん", "A:砂糖"]   # ＊ members
      - [boil]                        # 煮立ったら (rule 3)
      - [cover]                       # 落とし蓋をする (webstyle13: the lid itself not coded)
      - [simmer, "C:medium", "S:15分"]   # 弱めの中火 is medium (section 3)
    dropped: [not-procedure]          # the step title 「煮る」 (rule 9)
  - n: 5
    tasks:
      - [cover]                       # 落とし蓋を取る (蓋を取る)
      - [mix, "S:時々"]               # 混ぜながら (rule 2)
      - [simmer]                      # 煮詰める; 煮汁がほぼなくなるまで: a state
  - n: 6
    tasks:
      - [transfer, "U:バット"]        # 広げる
      - [rest]                        # 冷ます
      - [add, "U:保存容器"]           # ? the storage sentence keeps its 入れる; 5日 and 1か月 are shelf lives, not S of the task
  - n: 7
    excluded: comment                 # a serving idea (〜のもおすすめ)
