# Gold for n01-hoikoro.txt (webstyle5, writer n: food blogger; written and annotated blind from the spec; CC0-1.0).
# Steps are blocks separated by blank lines; each line of a block ends a sentence.
id: n01-hoikoro
recipe: n01-hoikoro.txt
steps:
  - n: 1
    tasks:
      - [trim, "F:キャベツ"]       # 芯を除く; the part is not coded (NOTES 11)
      - [cut]
      - [trim, "F:ピーマン"]       # 種を取る
      - [cut]
      - [cut, "F:長ねぎ"]          # parallel construction (rule 4)
      - [cut, "F:にんにく", "F:しょうが"]   # ? the sentence ends on the cut noun with the verb left out (NOTES 9); the aside gives no codes
  - n: 2
    tasks:
      - [cut, "F:豚バラ肉|豚バラ薄切り肉"]
      - [add, "U:ボウル|ボール"]
      - [knead, "A:酒", "F:片栗粉"]   # もみ込む: the first verb (揉む) decides
    dropped: [comment]             # the reason remark (〜と…なる)
  - n: 3
    tasks:
      - [add, "U:器", "A:味噌", "A:砂糖", "A:しょうゆ", "A:酒", "A:オイスターソース"]   # group 【A】; 小さめ is size
      - [mix, "S:よく"]
    dropped: [comment]             # a tip worded 〜ておくと…やすい (NOTES 5), though it names a listed verb
  - n: 4
    tasks:
      - [add, "E:フライパン", "A:サラダ油"]   # 半量: quantity
      - [heat, "C:high"]
      - [stir_fry, "F:キャベツ", "F:ピーマン", "S:1分"]
      # the oil-coats clause is a state clause
      - [transfer, "U:お皿|皿"]    # ? 〜ておきましょう as the instruction itself, not advice after the fact: kept (rule 8)
    dropped: [comment]             # 〜のがポイント
  - n: 5
    tasks:
      - [add, "E:フライパン", "A:サラダ油", "F:にんにく", "F:しょうが", "A:豆板醤"]
      - [heat, "C:low"]
      - [stir_fry, "S:じっくり"]   # a reason clause (〜ので) and the until-aroma state clause give no task; the instruction is kept
  - n: 6
    tasks:
      # aroma clause: state
      - [add, "F:豚バラ肉|豚バラ薄切り肉"]
      - [heat, "C:medium"]
      - [stir_fry]                 # until-colour-change clause: state
    dropped: [conditional, comment]   # 〜ようなら…拭き取って; the remark that follows it
  - n: 7
    tasks:
      - [add, "F:@4|野菜"]         # a food named with a reference is one code (rule 10)
      - [add, "F:長ねぎ"]
      - [mix, "A:味噌", "A:砂糖", "A:しょうゆ", "A:酒", "A:オイスターソース"]   # もう一度: sequence (NOTES 13)
      - [pour]                     # the group is coded once, on the mix (NOTES 11)
      - [stir_fry, "C:high", "S:手早く"]
      # glossy clause: state
      - [pour, "A:ごま油"]
      - [heat_off]
  - n: 8
    tasks:
      - [transfer, "U:器"]         # …たらできあがりです with an action: kept whole
    dropped: [comment, comment]    # the joke; the ★ reader-comment line
