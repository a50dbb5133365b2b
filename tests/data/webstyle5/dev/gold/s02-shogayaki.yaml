# Gold for s02-shogayaki.txt (webstyle5, writer s: seasoning maker; written and annotated blind from the spec;
# CC0-1.0). Each line is a step; (1) numbering with a half-width space after it.
id: s02-shogayaki
recipe: s02-shogayaki.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:キャベツ"]
      - [marinate, "A:冷水|水"]    # さらす; making it crisp (シャキッとさせる) is no operation
      - [drain]
  - n: 2
    tasks:
      - [cut, "F:玉ねぎ"]
  - n: 3
    tasks:
      - [mix, "F:しょうが|しょうが（すりおろし）", "A:しょうゆ", "A:マルミ本みりん|本みりん|みりん", "A:酒", "A:砂糖"]   # group 【A】; grated ginger is F (NOTES 14)
      - [marinate, "F:豚肉|豚ロース薄切り肉", "S:10分"]   # 漬ける
  - n: 4
    tasks:
      - [drain, "F:@3|豚肉", "S:軽く"]   # 汁け not coded (rule 6)
      - [sprinkle, "F:薄力粉", "S:薄く"] # 薄く of flour spread thin is S (NOTES 13)
  - n: 5
    tasks:
      - [heat, "E:フライパン", "A:サラダ油"]
      - [transfer, "F:豚肉|豚ロース薄切り肉"]   # 広げ入れる: first verb 広げる, transfer (rule 4)
      - [bake, "C:medium"]         # 両面 only locates
      # browned clause restates the bake (rule 2a)
      - [transfer]                 # 寄せる (to the side)
      - [add, "F:玉ねぎ"]
      - [stir_fry]
  - n: 6
    tasks:
      - [add, "F:@3|漬け汁"]       # a recipe's own 漬け汁 is F (section 1)
      - [mix]                      # からめながら (rule 2)
      - [simmer]                   # 煮詰める
  - n: 7
    tasks:
      - [transfer, "U:器", "F:@1|キャベツ"]   # ? 〜とともに盛る: the cabbage is placed too, coded on the transfer
