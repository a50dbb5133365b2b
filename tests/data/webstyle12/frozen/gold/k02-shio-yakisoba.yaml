# Gold for k02-shio-yakisoba.html (webstyle12, writer k: a 関西弁 food blogger; written and annotated blind from the
# spec; CC0-1.0). HTML with JSON-LD in an @graph (Person, BlogPosting, Recipe with @id references); HowToSteps with
# `position` and `text`; the body not annotated.
id: k02-shio-yakisoba
recipe: k02-shio-yakisoba.html
steps:
  - n: 1
    tasks:
      - [microwave, "E:電子レンジ", "U:袋", "S:1分"]   # ? レンジでチンする; 600W not S; 袋のまま: a clause with no operation, its U word on the task (webstyle11 h06 10)
    dropped: [not-procedure, comment] # ? まずは麺や: a heading the step carries out (rule 9); a reason
  - n: 2
    tasks:
      - [cut, "F:豚バラ|豚バラ肉"]    # a parallel construction (rule 4): one task per food; 3cm幅: a size
      - [cut, "F:キャベツ"]
      - [cut, "F:にんじん"]
      - [cut, "F:長ねぎ"]             # 斜め薄切り: 斜め not S
  - n: 3
    tasks:
      - [add, "E:フライパン", "A:ごま油"]   # 油ひいて
      - [heat, "C:medium"]            # ? 強めの中火 as medium
      - [stir_fry, "F:豚バラ|豚バラ肉", "S:じゅーっと"]   # ? a mimetic adverb as S
    dropped: [comment]                # 脂が出てきたらええ感じや: a state remark
  - n: 4
    tasks:
      - [add, "F:にんじん", "F:キャベツ|キャベツの芯"]   # ? キャベツの芯の方から: the part named, coded as キャベツ
      - [stir_fry]
      - [add, "F:キャベツ|キャベツの葉", "F:長ねぎ"]   # しんなりしてきたら: a state
      - [stir_fry, "S:さっと"]
      - [transfer, "U:皿"]            # 取り出しとく; いったん not S
  - n: 5
    tasks:
      - [add, "E:フライパン", "F:麺|中華蒸し麺"]   # 同じ: no code
      - [sprinkle, "A:酒"]            # 振る
      - [mix]                         # ほぐしながら (rule 2)
      - [bake, "S:2分"]               # 焼き目がつくまで: a state; ほったらかしで: not S
    dropped: [comment]
  - n: 6
    tasks:
      - [transfer, "F:具"]            # 戻す (as listed: transfer)
      - [add, "A:鶏ガラスープの素", "A:塩", "A:こしょう", "F:レモン汁"]
      - [stir_fry, "C:high", "S:一気に"]   # 炒め合わせる
  - n: 7
    tasks:
      - [transfer, "U:皿"]            # ? 盛る; 黒こしょうを挽く: 挽く has no row, no task; its mimetic has no later task; 完成や in the same sentence
    dropped: [comment]                # beer talk
