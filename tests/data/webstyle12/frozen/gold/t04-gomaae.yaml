# Gold for t04-gomaae.txt (webstyle12, writer t: a temple / 精進料理 column; written and annotated blind from the spec;
# CC0-1.0). Recipe data; group mark ＊.
id: t04-gomaae
recipe: t04-gomaae.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:ほうれん草"]         # ? 切り込みを入れる read as cut (webstyle11 NOTES 14)
      - [wash, "U:ボウル", "A:水", "S:丁寧に"]   # ? 洗い落とす (rule 4: 洗う); ボウルに張った水: 張る has no row, the head noun 水 coded on the main task (rule 12), its U word attaches (rule 5); 泥 not coded
  - n: 2
    tasks:
      - [boil, "E:鍋", "A:湯"]        # 沸かす; たっぷり not S
      - [add, "A:塩"]
  - n: 3
    tasks:
      - [add, "F:ほうれん草", "A:湯"] # 湯に: the destination (rule 5)
      - [parboil, "S:十秒|10秒"]
      - [parboil, "S:三十秒|30秒"]    # 沈める has no row; さらに not S
  - n: 4
    tasks:
      - [transfer, "A:冷水|水"]       # ? 冷水に取る: 取る into something; すぐに not S; 色止めをする and 揃える have no row
      - [drain, "S:しっかり"]         # 絞る
  - n: 5
    tasks:
      - [cut]                         # 三cmの長さに: a size
      - [drain, "S:軽く"]             # 絞っておく; もう一度 not S
  - n: 6
    tasks:
      - [add, "F:黒胡麻", "E:フライパン"]
      - [transfer, "C:low", "S:軽く", "U:擂り鉢"]   # ? 煎る has no row: its C and S words attach to the next task (rule 5)
      - [crush]                       # ? 擂る read as crush (NOTES); 半ずりになるまで: a state
    dropped: [comment]
  - n: 7
    tasks:
      - [add, "A:砂糖", "A:醤油", "A:昆布だし", "U:擂り鉢"]   # ＊: the marked ingredients in list order
      - [mix, "T:擂り粉木", "S:よく"]   # 和え衣を作る: 作る has no row
  - n: 8
    tasks:
      - [mix, "F:ほうれん草", "F:和え衣"]   # 和える; 食べる直前に: no code
    dropped: [comment]
  - n: 9
    tasks:
      - [transfer, "U:小鉢"]          # ? こんもりと: the shape of the heap, not S (like 彩りよく, webstyle11)
