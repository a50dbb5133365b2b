# Gold for o06-sukiyaki.txt (webstyle11, writer o: a transcription of a Showa magazine supplement; written and annotated
# blind from the spec; CC0-1.0). Steps numbered with a full-width digit and an ideographic space; group 【割下】 named
# 「割下」 and 「割下は材料を」.
id: o06-sukiyaki
recipe: o06-sukiyaki.txt
steps:
  - n: 1
    tasks:
      - [mix, "E:小鍋|鍋", "A:醤油|しょうゆ", "A:味醂|みりん", "A:砂糖", "A:水"]   # ? 割下は材料を: the group's members (section 2); 合はせる as mix
      - [boil]                        # ? 一煮立ちさせる read as 煮立たせる
      - [rest]                        # 冷まして置く
  - n: 2
    tasks:
      - [cut, "F:葱|ねぎ"]            # 斜めに一寸五分位に: a size
      - [cut, "F:焼豆腐"]
      - [parboil, "F:白滝", "A:熱湯", "S:さつと|さっと"]
      - [cut]                         # 食べよい長さに: a size
      - [cut, "F:春菊"]               # 切り落とす (rule 4)
      - [wash, "S:よく"]
  - n: 3
    tasks:
      - [heat, "E:鉄鍋"]              # ? 火にかけて熱し: one act, one task (webstyle10 NOTES 12)
      - [add, "A:牛脂"]               # 行き渡らせる has no row; 鍋一面に: no code
  - n: 4
    tasks:
      - [add, "F:肉|牛肉"]            # ? ひろげて入れる: one act, the main verb 入れる; 数枚: a quantity
      - [pour, "A:醤油|しょうゆ", "A:味醂|みりん", "A:砂糖", "A:水"]   # ? 割下 named by the group's name: its members, though mixed in step 1 (webstyle10 v05 7)
      - [flip]                        # 返すがよい: the old book's instruction; 色の変りかけた所で: a state
  - n: 5
    tasks:
      - [transfer, "F:肉|牛肉"]       # ? 片寄せる read as 寄せる
      - [add, "F:葱|ねぎ", "F:焼豆腐", "F:白滝"]
      - [add, "A:醤油|しょうゆ", "A:味醂|みりん", "A:砂糖", "A:水"]   # 割下を足しながら
      - [simmer]
  - n: 6
    tasks:
      - [add, "F:春菊"]               # 煮えすぎぬやう: a negated purpose, no task; 最後に: not S
  - n: 7
    tasks:
      - [simmer]                      # ? 煮詰まつたら: the intransitive of 煮詰める (rule 14), not a restatement (an add came between)
      - [add, "A:水"]                 # ? 補ふ read as 足す (rule 15); 又は割下: an alternative, no codes
      - [mix, "F:生卵|卵"]            # ? 溶く at the table; the sentence is kept for its action; 頂く has no row
