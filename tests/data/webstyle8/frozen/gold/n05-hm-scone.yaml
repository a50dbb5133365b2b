# Gold for n05-hm-scone.txt (webstyle8, writer n: an SNS post turned recipe; written and annotated blind from the
# spec; CC0-1.0). One step a line, no 。 at the line ends; scones kneaded in a bag, baked in a toaster.
id: n05-hm-scone
recipe: n05-hm-scone.txt
steps:
  - n: 1
    tasks:
      - [add, "U:ポリ袋|袋", "F:HM|ホットケーキミックス", "A:サラダ油"]
      - [knead]                       # 揉む; 袋の上から: no code; ポロポロにする: no row
  - n: 2
    tasks:
      - [add, "F:牛乳", "F:チョコチップ"]
      - [knead]                       # ひとまとまりになるまで: a state; （こねすぎない！）: an aside
  - n: 3
    tasks:
      - [transfer]                    # ? 袋から出す as 取り出す (rule 15)
      - [sprinkle, "F:打ち粉|強力粉|強力粉（打ち粉）"]   # ? 打ち粉した: a relative clause, 打ち粉する as 振る (rule 15); 台 has no code type
      - [shape]                       # のばす; 2cm厚さの四角に: a shape
      - [cut, "T:包丁"]               # 8等分に: no code
  - n: 4
    tasks:
      - [transfer, "U:アルミホイル", "U:天板"]   # 敷いた: a relative clause (rule 12); a sheet that lines is U; 天板 U (webstyle7 NOTES 15)
      - [transfer, "U:天板"]          # 並べる
      - [spread, "F:牛乳", "T:ハケ"]  # 塗る; （分量外）: an aside; 表面: a part
  - n: 5
    tasks:
      - [bake, "E:トースター", "S:15分"]   # （1000W）: an aside
      - [cover, "U:アルミホイル"]     # ? かぶせる (foil over the scones) as 蓋をする; an optional clause in a sentence with another action is kept (rule 8)
  - n: 6
    excluded: comment                 # a sign (〜たら焼けてる証拠), as 〜が合図です (webstyle7 NOTES 4)
  - n: 7
    tasks:
      - [rest]                        # ? 粗熱とれたら (rule 3) in a sentence about when to eat: the only task
    dropped: [comment]                # 冷めたら…温め直すと…復活: advice, hypothetical 〜と
