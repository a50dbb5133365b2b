# Gold for k05-mentai-cream-udon.txt (webstyle7, writer k: recipe-video site captions; written and annotated blind
# from the spec; CC0-1.0). One step a line; microwave only; groups (A) and (トッピング) as headers alone on a line.
id: k05-mentai-cream-udon
recipe: k05-mentai-cream-udon.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:明太子"]           # 切り込みを入れる is 包丁を入れる (webstyle6 NOTES 9a); 薄皮 is a part
      - [transfer, "T:スプーン"]    # ? しごき出す: しごく has no row, the second verb 出す (take out) decides, as かき出す (webstyle6 NOTES 9)
  - n: 2
    tasks:
      - [cut, "F:大葉"]
  - n: 3
    tasks:
      - [add, "U:耐熱ボウル", "F:牛乳", "A:めんつゆ（2倍濃縮）|めんつゆ", "A:バター", "F:片栗粉"]   # group (A)
      - [mix, "S:よく"]             # ? 溶けるまで: an until-clause, read as a state (no dissolve task)
  - n: 4
    tasks:
      - [microwave, "F:冷凍うどん|うどん", "E:電子レンジ|レンジ", "S:3分"]   # 解凍する has no row; 袋のまま: no code; the brackets (600W), (500Wなら…) give no code (rule 1)
  - n: 5
    tasks:
      - [add, "U:ボウル|ボール|耐熱ボウル", "F:@3", "F:うどん|冷凍うどん"]   # a container with a reference (rule 10)
      - [cover, "U:ラップ", "S:ふんわりと|ふんわり"]
      - [heat, "S:2分"]             # ? 600Wで加熱 with no レンジ written: heat (webstyle6 NOTES 16)
  - n: 6
    tasks:
      - [transfer]                  # 取り出す
      - [add, "F:明太子"]           # 2/3: quantity
      - [mix, "S:よく"]             # 全体: no code
  - n: 7
    tasks:
      - [transfer, "U:器"]
      - [transfer, "F:明太子", "F:刻みのり|のり", "F:大葉"]   # のせたら完成 (rule 3); 残りの: quantity
    dropped: [comment]              # ※ note: advice worded as an instruction (rule 8)
