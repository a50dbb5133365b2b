# Gold for b18-sunomono.txt (written for this project, CC0-1.0). One step a line.
id: b18-sunomono
recipe: b18-sunomono.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:きゅうり", "T:スライサー"]  # 薄い輪切り: the shape of the cut, not S
      - [sprinkle, "A:塩"]  # group A (one member)
      - [knead, "S:軽く"]  # もむ
      - [rest, "S:5分"]  # 置く with a duration
      - [drain, "S:ぎゅっと"]  # しんなりしたら is a state clause
    dropped: [comment]  # 〜ことで…なじみます
  - n: 2
    tasks:
      - [marinate, "F:わかめ|乾燥わかめ", "A:水", "S:5分"]  # 浸す; たっぷり is a quantity
      # ? 戻す here means rehydrate, not put back: read as a verb not in the table (as 落とす in puripuri-1), no task
      - [drain]
    dropped: [conditional, comment]  # 大きければ: the sentence's only action depends on a judgement; the ※ note
  - n: 3
    tasks:
      - [mix, "U:ボウル", "A:酢", "A:砂糖", "A:しょうゆ", "A:塩"]  # header 【B 甘酢だれ】: group B, named 甘酢だれ
      - [add, "F:@1", "F:@2", "F:しらす干し"]
      - [mix]
      - [transfer, "U:器"]
    dropped: [comment]
