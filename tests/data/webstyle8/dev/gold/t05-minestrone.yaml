# Gold for t05-minestrone.txt (webstyle8, writer t: a translated foreign-cuisine site; written and annotated blind
# from the spec; CC0-1.0). Steps are blocks (numbered from 1: 「STEP 1」 is not a step-number form of
# recipe-format.md); each block opens with a heading line 「STEP n　…」, its own sentence, not-procedure (rule 9).
id: t05-minestrone
recipe: t05-minestrone.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:玉ねぎ", "F:にんじん", "F:セロリ", "F:じゃがいも", "F:ズッキーニ"]   # サイコロに: a shape
      - [marinate, "F:じゃがいも", "A:水", "S:5分"]   # さらす
      - [drain]                       # 水を切る
    dropped: [not-procedure]          # 「STEP 1　野菜の準備」
  - n: 2
    tasks:
      - [add, "E:鍋", "A:オリーブオイル"]
      - [heat, "C:low"]               # ? 弱い火にかける: 弱火 in other words
      - [add, "F:玉ねぎ", "F:にんじん", "F:セロリ"]
      - [stir_fry, "S:10分", "S:ゆっくり"]   # ? ゆっくり as a manner adverb
    dropped: [not-procedure, comment] # the heading; 焦がさないことが大切: negated advice
  - n: 3
    tasks:
      - [cut, "F:ベーコン"]           # 切った: a relative clause (rule 12)
      - [add, "F:ベーコン"]
      - [stir_fry, "S:2分"]
      - [add, "F:じゃがいも", "F:ズッキーニ"]
      - [add, "F:トマト缶|トマト缶（カット）", "A:水", "A:コンソメ|コンソメ（固形）", "A:ローリエ"]   # canned food F; a dried herb A
      - [heat, "C:high"]              # 強火にする
      - [boil]                        # 沸騰したら
      - [skim]                        # アクを取る
      - [cover]                       # ? フタをずらしてのせる as 蓋をする (the lid ajar); ずらす has no row
      - [simmer, "C:low", "S:20分"]
    dropped: [not-procedure]
  - n: 4
    tasks:
      - [season, "A:塩", "A:黒こしょう|こしょう"]   # 味を整える
      - [transfer, "A:ローリエ"]      # 取り出す
      - [pour, "U:器"]                # 注ぐ
      - [grate, "F:パルミジャーノ|パルミジャーノ・レッジャーノ"]
      - [pour]                        # ? かける of grated cheese: the listed row as written (pour)
    dropped: [not-procedure, comment] # the heading; 次の日は…: a remark
