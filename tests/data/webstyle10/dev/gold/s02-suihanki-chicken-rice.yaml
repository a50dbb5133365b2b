# Gold for s02-suihanki-chicken-rice.json (webstyle10, writer s: a student's single-portion post; written and
# annotated blind from the spec; CC0-1.0). JSON-LD, HowToSteps with `position` (not annotated) and `text`.
id: s02-suihanki-chicken-rice
recipe: s02-suihanki-chicken-rice.json
steps:
  - n: 1
    tasks:
      - [wash, "F:米"]                # 研ぐ
      - [add, "E:炊飯器"]             # 内釜: no code (webstyle9 NOTES 16)
    dropped: [conditional]            # 無洗米なら…
  - n: 2
    tasks:
      - [add, "A:ケチャップ", "A:コンソメ|コンソメ（顆粒）"]
      - [add, "A:水"]                 # 1合の目盛りまで: a quantity
      - [mix, "S:ざっくり"]           # ? ざっくり as an adverb of manner (like さっくり)
    dropped: [comment]                # 〜のがコツ
  - n: 3
    tasks:
      - [cut, "F:鶏肉|鶏もも肉", "T:キッチンバサミ"]   # 一口大: a size
      - [transfer]                    # のせる; そのまま, 上に: no code
    dropped: [comment]
  - n: 4
    tasks:
      - [cut, "F:玉ねぎ"]
      - [transfer]
    dropped: [conditional]            # an alternative for lazy days (〜でもいい)
  - n: 5
    tasks:
      - [sprinkle, "A:塩こしょう"]
      - [simmer]                      # 炊く; 普通モード: no code
  - n: 6
    tasks:
      # 炊けたら: restates the 炊く just instructed, across the step boundary (rule 13)
      - [add, "A:バター"]
      - [mix, "T:しゃもじ", "S:よく"] # 全体を: no code
  - n: 7
    tasks:
      - [transfer, "U:お皿|皿"]       # 盛る; 完成 in the same sentence
    dropped: [conditional]            # ? 〜ればオムライス風にも: an optional variant
