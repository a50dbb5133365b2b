# Gold for m02-teriyaki.json (webstyle11, writer m: a meal-kit instruction card; written and annotated blind from the
# spec; CC0-1.0). JSON-LD, HowToSteps whose `name` is a 【】 title (a title, not a sentence: not annotated) and `text`.
id: m02-teriyaki
recipe: m02-teriyaki.json
steps:
  - n: 1
    tasks:
      - [transfer, "F:鶏もも肉", "U:袋"]   # 取り出す from the bag; the topic coded on its chain's first task
      - [wipe, "T:キッチンペーパー"]  # 水気 not coded (rule 6)
      - [cut, "F:ししとう", "T:包丁"]   # ? 切り込みを入れる read as cut (rule 15, like 包丁を入れる)
  - n: 2
    tasks:
      - [sprinkle, "F:鶏肉|鶏もも肉", "F:片栗粉|黄袋"]   # 鶏肉の両面に: a food as destination (rule 5); 黄袋の片栗粉 one code; 薄く not S
  - n: 3
    tasks:
      - [add, "E:フライパン", "A:サラダ油"]   # 油をひく
      - [heat, "C:medium"]
      - [add, "F:鶏肉|鶏もも肉"]     # 皮目を下にして: no row
      - [bake, "T:フライ返し", "S:5分"]   # ? 押さえながら has no row: its tool attaches to the next task (rule 5)
  - n: 4
    tasks:
      - [flip]                        # 皮がこんがりしたら: a state
      - [add, "F:ししとう"]
      - [cover]
      - [bake, "C:low", "S:6分"]      # 蒸し焼きにする
  - n: 5
    tasks:
      - [transfer, "F:ししとう"]      # 取り出しておく; 先に: not S
      - [wipe, "T:キッチンペーパー"]  # 脂 not coded (rule 6)
  - n: 6
    tasks:
      - [add, "A:たれ|照り焼きのたれ|赤袋"]   # ? a bought sauce typed A (section 1: sauces); 赤袋のたれ one code
      - [simmer, "C:medium"]          # 煮からめる
      - [heat_off]                    # とろみがついたら: a state
  - n: 7
    tasks:
      - [cut]                         # 食べやすく: not S
      - [transfer, "U:器"]
      - [serve, "F:ししとう"]
      - [pour, "E:フライパン", "A:たれ|照り焼きのたれ"]   # ? フライパンに残った: a relative clause with no row; its E word attaches to the pour
  - n: 8
    dropped: [comment, conditional]   # ? a ※ safety note (rule 8); 〜場合は…加熱してください
