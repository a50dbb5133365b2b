# Gold for o07-sriracha-chahan.html (webstyle13, writer o: a Japanese blogger living abroad; written and annotated
# blind from the spec; CC0-1.0). HTML with schema.org microdata only: each <li itemprop="recipeInstructions"> is a
# HowToStep (itemscope) whose <p itemprop="text"> is the step; <meta itemprop="position"> not annotated; comments and
# footer not annotated.
id: o07-sriracha-chahan
recipe: o07-sriracha-chahan.html
steps:
  - n: 1
    tasks:
      - [cut, "F:ベーコン"]           # parallel construction (rule 4)
      - [cut, "F:グリーンオニオン|グリーンオニオン（青ねぎ）"]   # 小口切りにする
  - n: 2
    tasks:
      - [crack, "U:ボウル", "F:卵"]   # 割り入れる (rule 4)
      - [mix]                         # 溶きほぐす
  - n: 3
    tasks:
      - [add, "E:スキレット|大きめのスキレット", "F:ベーコン"]
      - [stir_fry, "C:medium"]        # カリッとするまで: a state
    dropped: [comment]
  - n: 4
    tasks:
      - [add, "A:サラダ油"]           # 足す
      - [pour, "F:溶き卵|卵"]         # 流し入れる
      - [mix, "S:大きく"]             # ? 大きく of a stir as S (webstyle12 NOTES 22); 半熟になったら: a state
      - [add, "F:ご飯|ご飯（ジャスミンライス、前日の残り）"]   # すぐに: not S
  - n: 5
    tasks:
      - [mix, "T:ヘラ", "F:ご飯|ご飯（ジャスミンライス、前日の残り）"]   # ほぐしながら (rule 2)
      - [stir_fry, "C:high", "S:3分"]
  - n: 6
    tasks:
      - [pour, "E:鍋肌", "A:醤油"]    # ? 鍋肌 typed E (as webstyle12's 鍋底); 回し入れる
      - [season, "A:スリラチャ", "A:Kosher salt", "A:黒こしょう"]   # 味を調える
  - n: 7
    tasks:
      - [add, "F:グリーンオニオン|グリーンオニオン（青ねぎ）"]
      - [stir_fry, "S:さっと"]        # 炒め合わせる
      - [heat_off]
  - n: 8
    tasks:
      - [transfer, "U:皿"]
    dropped: [comment]                # the husband's habit
