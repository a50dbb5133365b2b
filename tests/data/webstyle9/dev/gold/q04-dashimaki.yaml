# Gold for q04-dashimaki.txt (webstyle9, writer q: a Q&A forum answer describing a procedure in prose; written and
# annotated blind from the spec; CC0-1.0). A rolled omelette in a 卵焼き器; opinions, a laugh 「（笑）」, an alternative
# tool.
id: q04-dashimaki
recipe: q04-dashimaki.txt
steps:
  - n: 1
    tasks:
      - [crack, "U:ボウル", "F:卵"]   # 割り入れる (rule 4)
      # ? 菜箸の先をボウルの底につけたまま左右に動かして: つける/動かす not operations; 菜箸 attaches to the next task (rule 5)
      - [mix, "T:菜箸"]               # 溶く; 白身を切るように: a manner clause (no cut)
    dropped: [comment]                # a reason and advice (泡立てると: hypothetical)
  - n: 2
    tasks:
      - [add, "A:だし汁", "A:薄口しょうゆ", "A:みりん", "A:塩"]
      - [mix]
    dropped: [comment]                # ? ざるでこすと…私は面倒なのでやりません: advice named as not done (webstyle8 NOTES 10)
  - n: 3
    tasks:
      - [heat, "E:卵焼き器", "C:medium"]   # ? 卵焼き器 typed E (a pan that stays on the stove)
      - [rest, "A:油|サラダ油", "T:キッチンペーパー"]   # ? なじませる (coating) as listed (webstyle8 NOTES 11b); 薄く: not S
    dropped: [no-cooking]             # a temperature check with chopsticks (webstyle8 NOTES 6)
  - n: 4
    tasks:
      - [pour, "F:卵液"]              # 流し入れる; 1/3: a quantity
      - [transfer]                    # 広げる; 全体に: no code
      - [crush, "T:菜箸"]             # つぶす; ぷくっとふくらんだところ: a state in a relative clause, not coded
  - n: 5
    tasks:
      - [wrap, "S:くるくると|くるくる"]   # 巻く; ? くるくると as S (manner); 半熟のうちに: a state; 奥から手前に: direction, no code
    dropped: [comment]                # a reassurance
  - n: 6
    tasks:
      # 巻いた卵: a relative clause restating the wrap just instructed (rule 13)
      - [transfer, "F:卵"]            # 寄せる
      - [rest, "A:油|サラダ油"]       # ? なじませる as listed; あいたところに: no code
      - [pour, "F:卵液"]              # 流す; 残りの…半分: a quantity
      - [wrap, "F:卵"]                # ? 巻いた卵を持ち上げて: with operations in between, the relative clause is a task again (rules 12, 13); 持ち上げる has no row
      - [pour, "F:卵液"]              # 下にも…流す
  - n: 7
    tasks:
      - [wrap]                        # 同じように手前に巻く
      # ? もう一度くり返します: くり返す has no row; no task (the repetition is not expanded)
  - n: 8
    tasks:
      - [wrap, "U:巻きす"]            # 包む; ? 巻きす typed U (a sheet that wraps, section 1 by use); 熱いうちに: a state
      - [shape]                       # 形を整える
      - [rest, "S:5分"]               # おく with a duration
    dropped: [conditional]            # 巻きすがなければ…代用できます
  - n: 9
    tasks:
      - [cut]                         # 食べやすく: not S
      - [transfer, "U:器"]
      - [serve, "F:大根おろし"]       # 添える
