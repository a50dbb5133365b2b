# Gold for o06-mug-pudding.txt (webstyle13, writer o: a Japanese blogger living abroad; written and annotated blind
# from the spec; CC0-1.0). Recipe data, steps `1.`, group 【カラメル】 whose members share names with the main list.
id: o06-mug-pudding
recipe: o06-mug-pudding.txt
steps:
  - n: 1
    tasks:
      - [add, "U:マグカップ|耐熱のマグカップ", "A:砂糖", "A:水"]   # 【カラメル】の砂糖と水: the group's members named
      - [microwave, "E:電子レンジ", "S:1分30秒"]
    dropped: [not-procedure]          # カラメルを作る: a step title (rule 9)
  - n: 2
    tasks:
      - [transfer]                    # 取り出す; 薄く色づいたら: a state
      - [pour, "U:ラメキン"]          # ? 等分して流す: 等分 has no row; a ramekin typed U; 2個: a quantity
    dropped: [comment]                # a warning
  - n: 3
    tasks:
      - [add, "U:耐熱ボウル|ボウル|別の耐熱ボウル", "F:牛乳|牛乳（whole milk）", "A:砂糖"]
      - [microwave, "E:レンジ|電子レンジ", "S:1分"]
      - [dissolve, "A:砂糖"]
  - n: 4
    tasks:
      - [crack, "U:ボウル", "F:卵"]   # 割りほぐす (rule 4)
      - [add, "F:@3", "S:少しずつ"]   # 加えながら (rule 2)
      - [mix, "T:泡立て器"]
      - [add, "A:バニラエクストラクト"]   # ? A (a flavouring)
  - n: 5
    tasks:
      - [drain, "T:茶こし"]           # ? こす (漉す) with a tea strainer typed T (webstyle12 NOTES 21)
      - [pour, "U:ラメキン"]
  - n: 6
    tasks:
      - [cover, "U:ラップ", "S:ふんわりと"]   # ラップをかける (webstyle12 NOTES 19)
      - [microwave, "S:4分"]          # ? a bare 加熱する at a power setting in a step of microwave work; 1個ずつ, 200W: not S
  - n: 7
    excluded: conditional             # 固まっていなければ…加熱する: a judgement
  - n: 8
    tasks:
      - [rest]                        # ? 粗熱を取る; ラップをしたまま: a state (〜たまま), no cover task (NOTES 17)
      - [rest, "E:冷蔵庫", "S:2時間以上|2時間"]   # 冷やす
