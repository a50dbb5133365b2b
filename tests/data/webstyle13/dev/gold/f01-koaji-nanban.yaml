# Gold for f01-koaji-nanban.txt (webstyle13, writer f: an angler's / hunter's blog; written and annotated blind from the
# spec; CC0-1.0). Recipe data, steps `1.`, group mark ◎.
id: f01-koaji-nanban
recipe: f01-koaji-nanban.txt
steps:
  - n: 1
    tasks:
      - [trim, "F:小アジ|小アジ（豆アジ）", "T:包丁"]   # ? 削ぎ取る: 削ぐ has no row, read by 取る (trim); ゼイゴ: the part removed, not coded (NOTES 14)
      - [trim]                        # エラと内臓を取り除く; 指で: no code
    dropped: [comment]                # boasting
  - n: 2
    tasks:
      - [wash, "A:流水", "S:よく"]    # ? 流水 (running water) typed A like 水
      - [wipe, "T:キッチンペーパー", "S:しっかり"]   # 拭き取る; 水気 not coded
  - n: 3
    tasks:
      - [cut, "F:玉ねぎ"]             # 薄切り (an elided verb, rule 4)
      - [cut, "F:にんじん", "F:ピーマン"]   # ? one clause, two foods (webstyle12 NOTES 18)
  - n: 4
    tasks:
      - [add, "U:バット", "A:酢", "A:醤油", "A:砂糖", "A:水", "A:鷹の爪|鷹の爪（輪切り）"]   # ◎ members; chilli is A
      - [mix]                         # 作る has no row
      - [marinate, "F:@3|野菜"]       # 3の野菜 (rule 10); 漬けておく
  - n: 5
    tasks:
      - [sprinkle, "F:アジ|小アジ", "A:塩"]   # アジに: a destination food
      - [rest, "S:10分"]
      - [wipe, "T:キッチンペーパー"]  # 出てきた水分 not coded (rule 6)
  - n: 6
    tasks:
      - [sprinkle, "F:片栗粉", "S:薄く"]   # ? 薄く of a coat as S (NOTES 18); 全体に: no code
  - n: 7
    tasks:
      - [heat, "A:揚げ油", "S:170℃"]
      - [add, "F:アジ|小アジ"]
      - [deep_fry, "S:5分", "S:じっくり"]   # カリッとなるまで: a state
  - n: 8
    tasks:
      - [marinate, "F:@4|南蛮酢"]     # ? 4の南蛮酢に: a destination named with a reference (rule 10); 揚げたて (a noun) not coded
    dropped: [comment]
  - n: 9
    tasks:
      - [rest, "E:冷蔵庫", "S:30分以上|30分"]   # ? 置いて味をなじませる: one act (rule 2a)
    dropped: [comment]
  - n: 10
    tasks:
      - [transfer, "U:器"]            # 盛る
      - [transfer, "F:野菜"]          # のせる
