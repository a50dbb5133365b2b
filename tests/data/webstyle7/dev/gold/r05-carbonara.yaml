# Gold for r05-carbonara.txt (webstyle7, writer r: a restaurant chef's column; written and annotated blind from the
# spec; CC0-1.0). One step a line; pasta (乳化).
id: r05-carbonara
recipe: r05-carbonara.txt
steps:
  - n: 1
    tasks:
      - [add, "U:ボウル|ボール", "F:卵黄", "F:全卵|卵", "F:チーズ|ペコリーノ・ロマーノ（すりおろし）|ペコリーノ・ロマーノ", "A:黒こしょう|粗挽き黒こしょう|こしょう"]
      - [mix, "T:フォーク", "S:よく"]   # 混ぜ合わせる
  - n: 2
    tasks:
      - [cut, "F:パンチェッタ|パンチェッタ（または厚切りベーコン）"]   # 拍子木切り: a cut style; the bracketed alternative gives no code
  - n: 3
    tasks:
      - [boil, "E:鍋", "A:湯"]      # 2L: quantity
      - [add, "A:塩|塩（ゆで用）"]
      - [parboil, "F:スパゲッティ"] # 表示時間どおりに: not S
  - n: 4
    tasks:
      - [add, "E:フライパン", "A:オリーブオイル", "F:パンチェッタ"]
      - [heat, "C:low"]             # 弱火にかける
      - [bake, "S:じっくり"]        # the until-crisp clause is a state; カリッと in it is not coded (rule 11)
  - n: 5
    tasks:
      - [heat_off]
      - [add, "F:ゆで汁"]           # ? お玉1杯 read as a quantity, not a tool
      - [rest, "E:フライパン"]      # ? ゆする has no row, its pan attaches to the next task (rule 5); なじませる taken as listed (rest) though it means combining
  - n: 6
    tasks:
      - [parboil, "F:スパゲッティ"] # ? ゆで上がった: relative clause with another operation in between, a task (rules 12, 14)
      - [transfer, "F:スパゲッティ", "T:トング", "E:フライパン", "F:@5"]   # 5のフライパン (rule 10)
      - [mix, "S:よく"]             # 絡める; 全体に: no code
  - n: 7
    tasks:
      # 温度が少し下がったところで: a state
      - [add, "F:@1|卵液"]          # 1の卵液 (rule 10)
      - [mix, "S:手早く"]           # 混ぜながら; とろりとさせる has no row
    dropped: [comment]              # warning; 火から下ろした状態: a state
  - n: 8
    excluded: conditional           # ? 〜ようなら…足して: the whole sentence hangs on a judgement (混ぜ続ける included)
  - n: 9
    tasks:
      - [transfer, "U:器"]
      - [sprinkle, "A:黒こしょう|黒こしょう（分量外）|こしょう"]   # たっぷり: quantity; 仕上げに: no code
