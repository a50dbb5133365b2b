# Gold for l04-karaage.txt (webstyle9, writer l: a live cooking-class stream, transcribed; written and annotated
# blind from the spec; CC0-1.0). Steps as blank-line blocks, each line of a block ends a sentence (webstyle8 NOTES 2);
# the group 【下味】 named 「下味の材料」.
id: l04-karaage
recipe: l04-karaage.txt
steps:
  - n: 1
    tasks:
      - [trim, "F:鶏肉|鶏もも肉"]     # 余分な脂と筋を取る
      - [cut]                         # ひと口大、だいたい40gくらい: a size and a quantity
    dropped: [comment]                # 〜と…そろいます: advice
  - n: 2
    tasks:
      - [add, "U:ポリ袋", "F:お肉|鶏もも肉", "A:しょうゆ", "A:酒", "A:おろしにんにく", "A:おろししょうが"]   # ? 下味の材料: the group; おろしにんにく/しょうが (grated, tubes) typed A as spices
      - [knead, "S:よーく|よく"]      # 揉み込む; ? よーく as よく
      - [rest, "E:冷蔵庫", "S:20分"]  # 置く with a duration (rule 11); で、このまま: no code
  - n: 3
    tasks:
      - [mix, "U:バット", "F:片栗粉", "F:薄力粉"]   # 合わせる
      - [drain, "F:お肉|鶏もも肉", "S:軽く"]        # 汁気を切る
      - [sprinkle, "S:まんべんなく"]  # まぶす
  - n: 4
    tasks:
      - [heat, "A:揚げ油", "S:170℃"]  # 温める
      - [transfer]                    # ? 皮を広げる: the listed 広げる as written (webstyle8 NOTES 11b); 皮 is not an ingredient line
      - [add, "F:お肉|鶏もも肉"]      # お肉を: the object of 入れる
      - [deep_fry, "S:3分"]
      - [transfer]                    # 取り出す; 一回: not S (webstyle8 NOTES 16)
      # 取り出したお肉: a relative clause restating the transfer just instructed (rule 2a)
      - [rest, "F:お肉|鶏もも肉", "U:バット", "U:網", "S:4分"]   # 休ませる; ? バットの網: two U words; ここ大事です inside the sentence
  - n: 5
    tasks:
      - [heat, "S:180℃"]              # ? 油の温度を…上げる read as 温める (rule 15), 油 not coded as the object of 温度; えー: a filler
      - [deep_fry, "S:1分", "S:カラッと"]   # もう一度: not S
    dropped: [comment]                # a viewer's question and the answer
  - n: 6
    tasks:
      - [drain, "S:よく"]             # 油を切る
      - [transfer, "U:お皿|皿"]
      - [serve, "F:レモン"]           # 添える; おしまいです in the same sentence
