# Gold for k02-sauce-yakisoba.txt (webstyle5, writer k: video-recipe / curation site; written and annotated blind
# from the spec; CC0-1.0). Steps are blocks separated by blank lines; each line of a block ends a sentence.
id: k02-sauce-yakisoba
recipe: k02-sauce-yakisoba.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:キャベツ"]       # parallel construction with elided verbs: one task per food (rule 4)
      - [cut, "F:にんじん"]
      - [cut, "F:玉ねぎ"]
      - [cut, "F:豚バラ肉|豚バラ薄切り肉"]
  - n: 2
    tasks:
      # opening the bag (開ける) is no operation; the loosen-easily purpose (ほぐれる, intransitive, not listed) gives no task
      - [microwave, "F:焼きそば麺|麺", "E:電子レンジ", "S:1分"]   # ? the topic goes to the first task of its chain, past the no-operation clause (NOTES 11)
  - n: 3
    tasks:
      - [heat, "E:フライパン", "A:サラダ油", "C:medium"]   # 半量 is a quantity (NOTES 12)
      - [add, "F:麺|焼きそば麺"]
      - [transfer]                 # 広げる (spread the noodles out) is transfer (section 3)
      - [bake, "S:2分"]            # without touching: no S (触る is no operation)
      # browned clause restates the bake just instructed (rule 2a)
      - [flip]
      - [bake, "S:1分"]
      - [transfer]                 # 取り出す
    dropped: [comment]             # ポイント line
  - n: 4
    tasks:
      - [add, "E:フライパン", "A:サラダ油"]   # 残り: a quantity; 同じ: no code
      - [stir_fry, "F:豚バラ肉|豚バラ薄切り肉"]
  - n: 5
    tasks:
      - [add, "F:にんじん", "F:玉ねぎ", "F:キャベツ"]   # の順に: order, no code
      - [stir_fry]
  - n: 6
    tasks:
      - [add, "F:@3|麺|焼きそば麺"]   # 戻し入れる is add (rule 4)
      - [pour, "A:水"]
      - [mix]                      # ほぐしながら (rule 2)
      - [stir_fry]
  - n: 7
    tasks:
      - [add, "A:ウスターソース", "A:オイスターソース", "A:こしょう"]   # group （A）; 半量 not coded
      - [stir_fry, "S:さっと"]
      - [add]                      # ? 残り (the rest of the group) is a quantity word, not the group's mark: no object (NOTES 12)
      - [mix]
  - n: 8
    tasks:
      - [transfer, "U:器"]
      - [serve, "F:紅しょうが", "F:青のり"]   # optional clause in a sentence with another action: kept (rule 8)
    dropped: [reference]           # こちらもどうぞ with a link (rule 16)
