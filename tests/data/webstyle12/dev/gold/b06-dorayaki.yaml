# Gold for b06-dorayaki.json (webstyle12, writer b: a bread and 和菓子 class handout; written and annotated blind from
# the spec; CC0-1.0). JSON-LD, HowToSteps with `name` (a title, not annotated), `text` and `url`; step 3's text holds
# a line break (rule 1: a sentence end); author as a list.
id: b06-dorayaki
recipe: b06-dorayaki.json
steps:
  - n: 1
    tasks:
      - [crack, "U:ボウル", "F:卵"]   # 割り入れる (rule 4)
      - [mix, "T:泡立て器"]           # ほぐす
      - [add, "A:砂糖", "A:はちみつ"] # honey typed A (section 1)
      - [mix, "S:2〜3分", "S:よく"]   # 白っぽくもったりするまで: a state
  - n: 2
    tasks:
      - [mix, "A:水", "F:重曹"]       # ? 水で溶いた重曹: a relative clause of 溶く (mix, rule 12); 大さじ1: a quantity; 重曹 typed F (webstyle11)
      - [add, "A:みりん", "F:重曹"]
      - [mix]
  - n: 3
    tasks:
      - [add, "F:薄力粉"]             # ? ふるい入れる (g06 4)
      - [mix, "T:ゴムべら", "S:さっくり"]   # 粉気がなくなるまで: a state
      - [cover, "U:ラップ"]           # the second line: its own sentence (rule 1)
      - [rest, "E:冷蔵庫", "S:30分"]  # 休ませる
  - n: 4
    tasks:
      - [transfer, "F:生地"]          # ? 取り出す (from the refrigerator)
      - [add, "A:水", "S:少しずつ"]   # 残りの: a quantity; 調節する has no row; お玉から…流れ落ちる: a state, its tool not coded (rule 2b)
    dropped: [comment]                # ※ advice in a note (rule 8)
  - n: 5
    tasks:
      - [heat, "E:ホットプレート", "S:160℃"]   # 温める
    dropped: [conditional]            # フライパンの場合は…: the whole sentence an alternative (〜場合は)
  - n: 6
    tasks:
      - [add, "F:生地"]               # ? 落とす (into, section 3) of batter onto the plate; お玉1杯分: a quantity (no tool code); 高い位置から: no code
      - [bake]                        # 直径8cmの円に: a size
  - n: 7
    tasks:
      - [flip]                        # 泡が出てきたら: a state
      - [bake, "S:30秒"]
      - [transfer]                    # 取り出す
  - n: 8
    tasks:
      - [bake, "F:皮"]                # ? 焼けた皮: a relative clause (rule 12), another operation (transfer) in between (rule 13)
      - [wrap, "U:布巾"]              # ? a dry cloth wrapping typed U (section 1); 乾かないように: a negated purpose
  - n: 9
    tasks:
      - [rest, "F:皮"]                # 皮が冷めたら (rule 14)
      - [wrap, "F:つぶあん"]          # 挟む; 2枚1組にする has no row
  - n: 10
    tasks:
      - [wrap, "U:ラップ"]            # 包む; 1個ずつ: no code
      - [rest, "S:10分"]              # ? 置く with a duration (rule 11); なじんで restates the rest (rule 2a); the 〜と result clause kept in the sentence
  - n: 11
    excluded: comment                 # ※ a tip
