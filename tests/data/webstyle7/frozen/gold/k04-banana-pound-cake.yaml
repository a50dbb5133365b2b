# Gold for k04-banana-pound-cake.txt (webstyle7, writer k: recipe-video site captions; written and annotated blind
# from the spec; CC0-1.0). One step a line; oven.
id: k04-banana-pound-cake
recipe: k04-banana-pound-cake.txt
steps:
  - n: 1
    tasks:
      - [heat, "E:オーブン", "S:170℃"]   # 予熱する: heat with no C (webstyle6 NOTES 16)
      - [transfer, "U:パウンド型|型", "U:クッキングシート"]   # 敷く (things); a lining sheet is U (section 1)
  - n: 2
    tasks:
      - [crush, "F:バナナ|バナナ（完熟）", "T:フォーク"]   # ? 粗めに read as a size, not S (rule 7); 1本: quantity
      - [cut]                       # ? 残りの1本: a quantity, the food word is not written in the clause
  - n: 3
    tasks:
      - [crush, "F:くるみ|くるみ（ローストしたもの）"]   # 砕く; 粗く: size; the hands are no tool
  - n: 4
    tasks:
      - [add, "U:ボウル|ボール", "F:卵", "A:砂糖"]
      - [mix, "T:泡立て器"]         # the until-whitish clause is a state
  - n: 5
    tasks:
      - [add, "A:サラダ油", "S:少しずつ"]
      - [mix]                       # 加えながら混ぜ (rule 2)
      - [crush, "F:バナナ"]         # 潰したバナナ: relative clause (rule 12)
      - [add, "F:牛乳", "F:バナナ"]
      - [mix]                       # さらに: sequence word
  - n: 6
    tasks:
      - [add, "F:ホットケーキミックス"]
      - [mix, "T:ゴムベラ|ヘラ", "S:さっくり"]   # ? さっくり as a manner adverb like ざっくり (webstyle6 NOTES 13)
  - n: 7
    tasks:
      - [add, "F:くるみ|くるみ（ローストしたもの）"]
      - [mix, "S:軽く"]
      - [pour, "U:型|パウンド型"]   # 流し入れる (rule 4)
  - n: 8
    tasks:
      - [transfer, "F:バナナ"]      # 並べる; 輪切りの: a cut noun, no task (webstyle6 NOTES 9); 表面 only locates
      - [bake, "E:オーブン", "S:170℃", "S:40分"]
  - n: 9
    excluded: no-cooking            # ? the skewer test, a doneness check read like tasting (webstyle6 NOTES 7)
  - n: 10
    tasks:
      - [transfer, "U:型"]          # ? 型から外す read as 取り出す (NOTES 9a), not trim; the source is coded
      - [rest, "U:網"]              # 冷ます; 網の上で: the place
    dropped: [comment]              # ポイント: 〜と…しっとりします
