# Gold for m6-soboro-renji.txt (webstyle14, writer m: a 作り置き / meal-prep blogger; written and annotated blind from
# the spec; CC0-1.0). Recipe data, `1.`, mark ☆; microwave only.
id: m6-soboro-renji
recipe: m6-soboro-renji.txt
steps:
  - n: 1
    tasks:
      - [add, "U:耐熱ボウル|ボウル", "F:ひき肉|鶏ひき肉", "A:醤油", "A:砂糖", "A:酒", "A:みりん", "F:おろし生姜"]   # ☆ members; grated ginger is F (webstyle12)
      - [mix, "T:菜箸", "S:よく"]     # ? 束ねる has no row: its T attaches to the next task (rule 5)
    dropped: [comment]                # advice (〜ておくと…仕上がります)
  - n: 2
    tasks:
      - [microwave, "E:電子レンジ", "S:3分"]   # ラップをせずに: negated, no task; （600W）: an aside
    dropped: [comment]                # a POINT line (a reason)
  - n: 3
    tasks:
      - [transfer]                    # ? 取り出す (from the oven): section 3's transfer
      - [mix, "T:泡立て器"]           # ? ほぐすように混ぜ: the ように clause names the same operation (rule 2a), one mix
      - [microwave, "S:3分"]          # 加熱する in a microwave step
  - n: 4
    tasks:
      - [mix]                         # もう一度: not S
      - [microwave, "S:1〜2分"]       # 汁気がほとんどなくなるまで: a state
    dropped: [comment]                # ? advice with a reason (様子を見ながら…追加してください); conditional is the other candidate
  - n: 5
    tasks:
      - [mix]
      - [rest]                        # 冷ます; 熱いうちに / そのまま: not codes
  - n: 6
    excluded: comment                 # ? a storage tip in 〜すれば…OK form (webstyle13 NOTES 8), a tip, a PFC line (3 sentences)
