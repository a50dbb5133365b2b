# Gold for h03-yaki-onigiri.txt (webstyle7, writer h: a busy parent's blog; written and annotated blind from the
# spec; CC0-1.0). Steps are blocks numbered 「1.」, each line ends a sentence; toaster; Kansai dialect.
id: h03-yaki-onigiri
recipe: h03-yaki-onigiri.txt
steps:
  - n: 1
    tasks:
      - [shape, "F:ごはん", "U:ラップ"]   # ? にぎる (shape a rice ball) read as 形を整える (rule 15); 6等分する has no row; a sheet that wraps is U
    dropped: [comment]              # 〜と…崩れへんよ: a remark (webstyle6 NOTES 5)
  - n: 2
    tasks:
      - [add, "U:器", "A:しょうゆ", "A:みりん", "A:砂糖", "A:ごま油"]   # group ◆; 小さい: no code
      - [mix, "T:スプーン", "S:よく"]   # たれを作っとく: 作る has no row
  - n: 3
    tasks:
      - [transfer, "E:トースター", "U:天板", "U:アルミホイル"]   # ? 敷く; トースターの天板: the tray typed U, its toaster coded too
      - [spread, "A:ごま油|ごま油（分量外）", "S:薄く"]   # ? 薄く as degree
      - [transfer, "F:おにぎり"]    # 並べる; おにぎり: the intermediate product
      - [bake, "S:5分"]             # 何もつけずに: negated; まずは: not S
  - n: 4
    tasks:
      # 表面が乾いてカリッとしたら: a state
      - [transfer]                  # 取り出す; 一度: not S
      - [spread, "T:ハケ", "F:たれ"]   # the recipe's own たれ is F
      - [flip]
      - [spread]                    # 塗ってな; 裏面: a part
  - n: 5
    tasks:
      - [bake, "E:トースター", "S:3〜4分"]   # 焦げ目がつくまで焼いたら: one bake (rule 2a); もう一度: not S
    dropped: [comment]              # advice (調整してください after a reason)
  - n: 6
    dropped: [conditional, conditional, reference]   # 〜場合は; 〜ときは (an option, webstyle6 NOTES 6); a link line (rule 16)
