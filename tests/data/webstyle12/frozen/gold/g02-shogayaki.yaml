# Gold for g02-shogayaki.txt (webstyle12, writer g: an AI chatbot's answer pasted by a user; written and annotated blind
# from the spec; CC0-1.0). Recipe data, steps `1.` with **bold** titles fused by 「：」; group ＜合わせ調味料＞.
id: g02-shogayaki
recipe: g02-shogayaki.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:玉ねぎ"]             # 薄切りにする; 繊維に沿って, 5mm幅: a size and direction
      - [cut, "F:キャベツ|キャベツ（付け合わせ）"]   # 千切りにする
      - [marinate, "A:水"]            # さらす; 〜しましょう here is the step's instruction (rule 8 names advice after the fact); シャキッとさせる has no row
    dropped: [not-procedure]          # the bold title fused by 「：」 (rule 9)
  - n: 2
    tasks:
      - [add, "U:ボウル", "A:醤油", "A:みりん", "A:酒", "F:すりおろし生姜"]   # ? 合わせ調味料の材料: the group's members; grated fresh ginger typed F (webstyle11)
      - [mix, "S:よく"]               # 混ぜ合わせる
    dropped: [not-procedure]
  - n: 3
    tasks:
      - [transfer, "F:豚肉|豚ロース薄切り肉"]   # ? 広げる meat (webstyle11 NOTES 15)
      - [sprinkle, "T:茶こし", "F:薄力粉"]   # ? ふる; a tea strainer used in the hand typed T; 薄く not S
    dropped: [not-procedure, comment] # the title; 💡コツ
  - n: 4
    tasks:
      - [add, "E:フライパン", "A:サラダ油"]
      - [heat, "C:medium"]
      - [transfer, "F:豚肉|豚ロース薄切り肉"]   # 並べ入れる (rule 4); 重ならないように: a negated manner
      - [bake, "S:1分"]               # ? 片面1分ずつ: the duration coded 1分; 焼き色がつくまで: a state
    dropped: [not-procedure]
  - n: 5
    tasks:
      - [add, "F:玉ねぎ"]
      - [stir_fry, "S:2分"]           # しんなりするまで: a state
    dropped: [not-procedure]
  - n: 6
    tasks:
      - [pour, "A:醤油", "A:みりん", "A:酒", "F:すりおろし生姜"]   # ? 合わせ調味料 named after step 2 mixed it: still the group's members (webstyle11 NOTES 4)
      - [mix, "C:high"]               # ? 絡めながら (mix); 強火で stands in its clause
      - [simmer]                      # 煮詰める; とろみがつくまで: a state
    dropped: [not-procedure]
  - n: 7
    tasks:
      - [transfer, "U:器", "F:キャベツ"]
      - [transfer, "F:生姜焼き"]      # のせる
      - [pour, "E:フライパン", "F:タレ"]   # フライパンに残った: 残る has no row, its E word attaches (rule 5, webstyle11 m02 7); the recipe's own たれ is F; 出来上がりです in the same sentence
    dropped: [not-procedure]
  - n: 8
    excluded: comment                 # ポイント：
  - n: 9
    excluded: comment                 # the chatbot's closing line
