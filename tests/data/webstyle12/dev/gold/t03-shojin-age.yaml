# Gold for t03-shojin-age.json (webstyle12, writer t: a temple / 精進料理 column; written and annotated blind from the
# spec; CC0-1.0). JSON-LD, HowToSteps with `text` only.
id: t03-shojin-age
recipe: t03-shojin-age.json
steps:
  - n: 1
    tasks:
      - [trim, "F:南瓜"]              # 種とわたを取り除く
      - [cut]                         # 五mm厚さ: a size
      - [peel, "F:蓮根"]              # the topic coded on its chain's first task (webstyle11)
      - [cut]                         # 輪切りにする
      - [marinate, "A:酢水"]          # さらす; 酢水 typed A (webstyle11)
  - n: 2
    tasks:
      - [trim, "F:茄子"]              # ? ヘタを落とす: 落とす in the sense of removing a calyx, read as ヘタを取る (trim), not add
      - [cut]                         # 縦四つに: a size
      - [cut, "F:舞茸"]               # 小房に分ける; 手で: a body part
      - [wash, "F:大葉"]
      - [wipe, "S:よく"]              # 水気 not coded (rule 6)
  - n: 3
    tasks:
      - [wipe, "F:蓮根"]              # 水気を拭いた蓮根: a relative clause (rule 12)
      - [transfer, "F:蓮根", "F:野菜", "U:バット"]   # 並べる
      - [sprinkle, "F:薄力粉|薄力粉（打ち粉用）"]   # ? はたく (dust with flour) read as まぶす (rule 15); 薄く not S
  - n: 4
    tasks:
      - [add, "U:ボウル", "A:冷水|水"]
      - [add, "F:薄力粉|薄力粉（衣用）"]
      - [mix, "T:菜箸", "S:ざっくりと|ざっくり"]   # ? ざっくりと as S (manner, like さっくり); 粘りが出ないように: a negated purpose
    dropped: [not-procedure, comment, comment]   # ? 衣を作ります: a heading the step then carries out (rule 9); two remarks
  - n: 5
    tasks:
      - [heat, "A:揚げ油", "S:百七十度|170度"]
    dropped: [no-cooking]             # ? a test drop of batter to judge the oil (like a skewer check, webstyle11 NOTES 10)
  - n: 6
    tasks:
      - [marinate, "F:野菜", "F:衣"]  # くぐらせる; 衣 typed F (an intermediate product)
      - [deep_fry, "F:南瓜", "F:蓮根", "S:二分半|2分半", "S:からりと|からり"]   # ? a parallel construction with the verb elided (rule 4): one task per clause (two foods each); からりと as S
      - [deep_fry, "F:茄子", "F:舞茸", "S:一分半|1分半", "S:からりと|からり"]   # ? as above
  - n: 7
    tasks:
      - [deep_fry, "F:大葉", "S:さっと"]   # ? 衣をつける: つける has no row (webstyle11), its food not coded; 片面だけに: no code
  - n: 8
    tasks:
      - [transfer, "U:網"]            # 網に取る; 揚がったものから restates the fry (rule 13); 網 typed U (webstyle11)
      - [drain]                       # 油を切る
  - n: 9
    tasks:
      - [transfer, "U:器", "U:懐紙"]  # ? 敷く (things); a paper laid under food typed U (section 1: a sheet that lines)
      - [transfer]                    # 盛る
      - [serve, "A:抹茶塩"]           # a salt mixture typed A
    dropped: [comment, comment]
