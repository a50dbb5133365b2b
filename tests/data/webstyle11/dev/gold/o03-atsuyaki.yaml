# Gold for o03-atsuyaki.txt (webstyle11, writer o: a transcription of a Showa household cookbook; written and annotated
# blind from the spec; CC0-1.0). Steps numbered ①…⑦; ruby in brackets; a figure caption after the last sentence of ⑥.
id: o03-atsuyaki
recipe: o03-atsuyaki.txt
steps:
  - n: 1
    tasks:
      - [mix, "F:卵", "S:よく"]       # 溶きほぐす
      - [add, "A:出し汁|だし", "A:砂糖", "A:醤油|しょうゆ", "A:塩"]
      - [mix, "S:静かに"]             # 混ぜ合はせる; ? 静かに as S (manner)
      - [drain]                       # ? 裏漉しにかける read as 漉す (rule 15); 〜て置くのがよい: the old book's instruction, kept
  - n: 2
    tasks:
      - [heat, "E:卵焼鍋", "C:high", "S:よく"]   # ? 強火にかけてよく熱し: two listed heat verbs for one act, one task (webstyle10 NOTES 12)
      - [add, "T:布巾|ふきん", "E:鍋|卵焼鍋", "A:油|胡麻油"]   # 油をひく; ? 布巾 used to spread oil typed T (section 1); 浸ませる has no row; the ruby gives no codes
  - n: 3
    tasks:
      - [heat, "S:やゝ|やや"]         # ? 火を弱める is heat (section 3) but names no C word; やゝ as S (degree)
      - [pour, "F:卵汁|卵"]           # 流し入れる; 三分の一: a quantity
      - [mix, "T:箸", "S:手早く"]     # かき混ぜる
      - [wrap]                        # 巻き寄せる (rule 4: 巻く); 半熟になつたら: a state
  - n: 4
    tasks:
      - [add, "A:油|胡麻油"]          # 油をひく; 再び: not S
      - [wrap, "F:玉子|卵"]           # ? 巻いた玉子: a relative clause, an add between it and the last wrap (rule 13); 送る has no row
      - [pour, "F:卵汁|卵"]           # 流す; 行き渡らせる has no row
  - n: 5
    tasks:
      - [wrap]                        # 同様にして: not S; 繰返す has no row
      - [bake]                        # 焼き上げる
  - n: 6
    tasks:
      - [transfer, "U:巻簾|巻きす|まきす"]   # 取る into something; 巻きす typed U (webstyle10)
      - [shape]                       # 形を整へる
      - [rest, "S:暫く|しばらく"]     # ? 暫く置く: 置く for a time (rule 11), 暫く as S
      - [cut]                         # 切り分ける (rule 4); 冷めてから restates the rest just instructed (rule 13)
    dropped: [comment]                # ? a bracketed figure caption after the 。 (rule 1 gives it no codes)
  - n: 7
    excluded: comment                 # warnings
