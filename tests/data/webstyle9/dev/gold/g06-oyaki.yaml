# Gold for g06-oyaki.json (webstyle9, writer g: a local government's 郷土料理 page; written and annotated blind from
# the spec; CC0-1.0). JSON-LD, recipeInstructions a list of plain strings, each one step; four opening with a
# bracketed label 【生地】【具】【包む】【焼き蒸し】 fused to the first sentence (rule 9: a heading, its own sentence).
id: g06-oyaki
recipe: g06-oyaki.json
steps:
  - n: 1
    tasks:
      - [add, "U:ボウル", "F:中力粉", "F:ベーキングパウダー", "A:塩"]   # ? ベーキングパウダー typed F (as e07)
      - [mix]
      - [add, "A:ぬるま湯|湯", "S:少しずつ"]   # 加えながら
      - [mix, "T:菜箸"]
    dropped: [not-procedure]          # ? 【生地】: a heading fused to the sentence (rule 9)
  - n: 2
    tasks:
      # ひとまとまりになったら: a state
      - [knead, "S:5分"]              # 手で: no code; ほど dropped
      - [cover, "U:ぬれぶきん|ふきん"]   # ? ぬれぶきんをかける read as ラップをする; a cloth that covers typed U (as l07)
      - [rest, "S:30分"]              # 休ませる
  - n: 3
    tasks:
      - [wash, "F:野沢菜漬け|野沢菜", "A:水"]   # 塩気を抜く: no row
      - [drain, "S:固く"]             # ? しぼる (squeeze); 固く: S? a degree adverb, as しっかり
      - [cut]                         # 刻む; 1cm幅: a size
    dropped: [not-procedure]          # 【具】
  - n: 4
    tasks:
      - [heat, "E:フライパン", "A:ごま油"]
      - [stir_fry, "F:野沢菜|野沢菜漬け"]
      - [season, "A:しょうゆ", "A:砂糖", "A:一味唐辛子"]   # 味をつける (味付けする)
      - [transfer, "U:バット"]        # 広げる
      - [rest]                        # 冷ます
  - n: 5
    tasks:
      # ? 8等分して: no row (as e04)
      - [shape]                       # 丸める; ? 生地を8等分して: its object belongs to the clause with no row (rule 2b), not coded
      - [shape]                       # のばす; 手のひらで: no code; 直径10cm: a size
      - [transfer, "F:具"]            # のせる
      - [transfer, "F:生地"]          # 寄せる; 周りの: no code
      # ? 口を閉じる has no row; しっかり in that clause is not coded (no later task)
    dropped: [not-procedure]          # 【包む】
  - n: 6
    tasks:
      - [heat, "E:フライパン", "A:サラダ油"]
      - [transfer]                    # 並べる; とじ目を下にして: no code
      - [bake, "C:medium", "S:3分"]   # 弱めの中火 is medium; 両面を…ずつ: no code
    dropped: [not-procedure]          # 【焼き蒸し】
  - n: 7
    tasks:
      - [pour, "A:水|水（蒸し焼き用）"]
      - [cover]                       # すぐ: not S
      - [bake, "C:low", "S:10分"]     # 蒸し焼きにする
  - n: 8
    tasks:
      - [cover]                       # ふたを取る
      # 水分をとばす: no row (as q06)
      - [transfer, "U:皿"]            # 取る into something
  - n: 9
    excluded: comment                 # ? 保存： a storage note, and its reheating advice (食べるときは…とよい: 〜とよい advice chosen over 〜ときは)
