id: 22-karaage
recipe: 22-karaage.json
# schema.org JSON-LD: steps are the HowToStep items, numbered from 1.
steps:
  - n: 1
    tasks:
      - [trim, "F:鶏肉|鶏もも肉"]                 # 余分な脂 (what is removed) is not coded
      - [cut]                                    # 一口大 is a size
  - n: 2
    tasks:
      # judgement: おろしにんにく / おろし生姜 are pastes of fresh food (F), and nouns (no grate task)
      - [add, "U:ボウル", "F:鶏肉|鶏もも肉", "A:醤油", "A:酒", "F:おろしにんにく", "F:おろし生姜"]
      - [knead, "S:よく"]                         # 揉み込む
      - [marinate, "E:冷蔵庫", "S:30分"]          # 漬け込む; judgement: 冷蔵庫 is E
  - n: 3
    tasks:
      - [drain, "S:軽く"]                         # 汁気を切る; 汁気 not coded
      - [sprinkle, "F:片栗粉"]                    # まぶす
  - n: 4
    tasks:
      - [heat, "A:揚げ油", "S:170度"]
      - [add, "F:鶏肉|鶏もも肉"]
      - [deep_fry, "S:3分"]                       # 揚げたら: temporal clause with an operation verb
      - [transfer]                               # 取り出す; 一度 is a sequence word
  - n: 5
    tasks:
      - [rest, "S:4分"]                           # 休ませる
      - [heat, "A:揚げ油", "S:180度"]
      - [add, "F:鶏肉|鶏もも肉"]                  # 戻し入れる is add (rule 4)
      - [deep_fry, "S:1分"]                       # もう一度 is a sequence word
  - n: 6
    tasks:
      - [drain, "S:よく"]                         # 油を切る
      - [transfer, "U:器"]
      - [serve, "F:レモン"]                       # 添える; optional clause in a sentence with other actions
