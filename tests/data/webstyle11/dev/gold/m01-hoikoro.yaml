# Gold for m01-hoikoro.txt (webstyle11, writer m: a meal-kit instruction card; written and annotated blind from the
# spec; CC0-1.0). Packets named by number and colour (具材パック①②, 白袋, 赤袋); 【】 step titles.
id: m01-hoikoro
recipe: m01-hoikoro.txt
steps:
  - n: 1
    tasks:
      - [transfer, "U:具材パック②|具材パック", "F:野菜"]   # ? 取り出す from a packet; the packet typed U like 袋
      - [cut, "F:キャベツ"]           # ? ちぎる under 大きければ: an optional clause inside a sentence with another action is kept (rule 8)
    dropped: [not-procedure, comment]   # 【準備】 a title (rule 9); カット済みです: information
  - n: 2
    tasks:
      - [add, "E:フライパン", "A:サラダ油"]
      - [heat, "C:medium"]
      - [transfer, "F:豚バラ肉"]      # 広げる (things spread in the pan)
      - [bake]
    dropped: [not-procedure]          # 【豚肉を焼く】
  - n: 3
    tasks:
      - [add, "A:白袋|しょうが・にんにくペースト"]   # ? a bought paste typed A like tube ginger; 色が変わったら: a state
      - [stir_fry, "S:さっと"]
  - n: 4
    tasks:
      - [add, "F:キャベツ", "F:ピーマン", "F:長ねぎ"]
      - [stir_fry, "C:high", "S:2分"]   # 炒め合わせる
    dropped: [not-procedure]          # 【野菜を炒める】
  - n: 5
    tasks:
      - [knead, "A:赤袋|回鍋肉のたれ", "S:よく"]   # ? もむ of a packet (to mix the sauce inside): the listed row as written; a bought sauce typed A
      - [pour]                        # 回し入れる; the object written once, on the first task
      - [mix]                         # 絡める
    dropped: [not-procedure]          # ? 【仕上げ】 a heading the step carries out
  - n: 6
    tasks:
      - [heat_off]
      - [transfer, "U:器"]
  - n: 7
    excluded: comment                 # ? a ※ safety note (rule 8) and a negated line; 中までしっかり加熱 restates the cooking, no new act
