# Gold for m01-chingensai-oyster.txt (webstyle4, writer m: recipe media; written and annotated blind from the spec; CC0-1.0).
id: m01-chingensai-oyster
recipe: m01-chingensai-oyster.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:チンゲン菜"]   # cut-off compound (rule 4); 根元 not coded
      - [cut]
      - [cut, "F:茎|チンゲン菜"]   # ? a part named as the topic of its own clause and acted on: part|food (NOTES 11)
      - [cut, "F:豚肉|豚肩ロース薄切り肉"]
      - [knead, "A:酒", "F:片栗粉"]   # rub-in compound: knead; group 下味 named by its name, every member
      - [cut, "F:にんにく"]
    dropped: [not-procedure]   # fused heading after a full-width space (rule 9)
  - n: 2
    tasks:
      - [add, "U:ボウル|ボール", "A:オイスターソース", "A:酒", "A:しょうゆ", "A:砂糖", "A:水"]   # the group by its name (合わせ調味料の材料)
      - [mix]
    dropped: [not-procedure]
  - n: 3
    tasks:
      - [add, "E:フライパン", "A:サラダ油", "F:にんにく"]
      - [heat, "C:low"]
      # aroma clause: state
      - [heat, "C:medium"]
      - [transfer, "F:豚肉|豚肩ロース薄切り肉"]   # spread-in compound: the first verb (広げる, transfer)
      - [stir_fry]               # the until-colour-changes clause is a state clause
      - [transfer]               # take out; いったん is a sequence word
    dropped: [not-procedure, comment]   # heading; POINT line
  - n: 4
    tasks:
      - [add, "E:フライパン", "F:茎|チンゲン菜"]   # ? the stalks as part|food (NOTES 11)
      - [stir_fry, "C:high", "S:1分"]
      - [add, "F:葉|チンゲン菜"]   # ?
      - [stir_fry, "S:さっと"]
    dropped: [not-procedure]
  - n: 5
    tasks:
      - [add, "F:@3|豚肉|豚肩ロース薄切り肉"]   # put-back-in compound is add (rule 4)
      - [mix, "A:オイスターソース", "A:酒", "A:しょうゆ", "A:砂糖", "A:水"]   # ? もう一度 as a sequence word; the group by its name, every member
      - [pour]
      - [stir_fry, "S:手早く"]
      - [transfer, "U:器"]
    dropped: [not-procedure]
