# Gold for n02-nasu-miso.txt (webstyle5, writer n: food blogger; written and annotated blind from the spec; CC0-1.0).
# Steps are blocks separated by blank lines; each line of a block ends a sentence.
id: n02-nasu-miso
recipe: n02-nasu-miso.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:なす"]            # 切り落とす: the first verb (rule 4); ヘタ not coded
      - [cut]
      - [cut]                      # 斜めに, 1cm幅: shape and size, not S
      - [add, "U:ボウル|ボール"]
      - [sprinkle, "A:塩"]
      - [mix, "S:軽く"]
      - [rest, "S:10分"]           # 置く with a duration (rule 11); the bracketed aside gives no codes (rule 1)
  - n: 2
    tasks:
      - [trim, "F:ピーマン"]       # 種とワタを取る; parts not coded
      - [cut]                      # the size-matching clause (そろえる) is no operation; its food is not coded
      - [mix, "A:味噌", "A:みりん", "A:砂糖", "A:酒", "A:水"]   # group 【A】
  - n: 3
    tasks:
      # the water-comes-out clause is a state clause
      - [drain, "S:軽く"]          # 絞る is drain; the hands are no tool code
    dropped: [comment]             # 〜と…なります remark (NOTES 5)
  - n: 4
    tasks:
      - [heat, "E:フライパン", "A:サラダ油", "C:medium"]
      - [transfer, "F:なす"]       # 並べ入れる is transfer (rule 4); 皮目から only locates
      - [bake, "S:2〜3分"]
      # browned clause restates the bake just instructed (rule 2a)
      - [flip]
    dropped: [conditional]         # 〜そうなら…足して: the sentence's only action hangs on a judgement
  - n: 5
    tasks:
      - [transfer, "F:なす"]       # 寄せる (to the side of the pan) is transfer
      - [add, "F:ひき肉|豚ひき肉"] # 空いたところ only locates
      - [mix]
      - [stir_fry]
    dropped: [comment]             # tip worded 〜ようにすると…おいしいです
  - n: 6
    tasks:
      # colour-change clause: state
      - [add, "F:ピーマン"]
      - [stir_fry]
      - [mix, "A:味噌", "A:みりん", "A:砂糖", "A:酒", "A:水"]   # もう一度: sequence word
      - [add]                      # the group is coded once, on the mix (NOTES 11)
      - [stir_fry, "S:1〜2分"]     # ? 炒め煮にする: a 炒め-compound noun with する, read as its first verb (rule 4, NOTES 10); the until clause is a state clause
      - [heat_off]
    dropped: [conditional, conditional]   # 〜場合は…足して; ? the next sentence carries on that alternative (その場合は, NOTES 6)
  - n: 7
    tasks:
      - [transfer, "U:器"]
      - [cut, "F:大葉"]            # relative clause ちぎった大葉 (rules 2, 12)
      - [sprinkle, "F:大葉", "F:白いりごま"]
    dropped: [comment]
