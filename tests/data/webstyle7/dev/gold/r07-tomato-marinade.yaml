# Gold for r07-tomato-marinade.txt (webstyle7, writer r: a restaurant chef's column; written and annotated blind
# from the spec; CC0-1.0). One step a line, numbered 「1　」 (full-width space); a salad with a dressing (湯むき, 乳化).
id: r07-tomato-marinade
recipe: r07-tomato-marinade.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:玉ねぎ"]
      - [marinate, "A:水", "S:10分"]   # さらす
      - [wrap, "T:キッチンペーパー"]   # ? paper wrapped round to blot typed T (webstyle6 NOTES 14)
      - [drain]                     # 絞る
  - n: 2
    tasks:
      - [trim, "F:トマト"]          # ? ヘタをくり抜く read as ヘタを取り除く (rule 15)
      - [cut]                       # 切り込みを入れる; 浅く and 十字: the shape of the cut; お尻 is a part
  - n: 3
    tasks:
      - [boil, "E:鍋", "A:湯"]
      - [transfer, "F:トマト", "T:網じゃくし"]   # ? のせる; a skimmer ladle typed T
      - [marinate, "S:10秒"]        # くぐらせる
      - [transfer, "A:氷水|水"]     # 氷水に取る; 皮がめくれてきたら: a state; すぐに: not S
  - n: 4
    tasks:
      - [rest]                      # ? 冷めたら after another operation: an intransitive temporal clause of rest (rule 14), no subject written
      - [peel]                      # 切り込みから: a place
      - [cut]                       # 6等分のくし形: a shape
  - n: 5
    tasks:
      - [add, "U:ボウル|ボール", "A:白ワインビネガー|ワインビネガー|ビネガー", "A:はちみつ", "A:塩"]   # Aの…: the named members
      - [mix, "T:泡立て器"]         # なじむまで: an until-clause, a state
      - [add, "A:オリーブオイル", "S:少しずつ"]   # ? 乳化させる has no row: no task
    dropped: [comment]              # 〜のがポイントです
  - n: 6
    tasks:
      - [add, "F:トマト", "F:玉ねぎ"]
      - [mix, "S:やさしく"]         # 和える
      - [cover, "U:ラップ"]
      - [rest, "E:冷蔵庫", "S:30分以上|30分"]
  - n: 7
    tasks:
      - [cut, "F:バジルの葉|バジル"] # ちぎる; 食べる直前に: a time, no code
      - [sprinkle]                  # 散らす
    dropped: [comment]              # ? a storage note worded 〜場合は…食べきってください: comment, not conditional (食べきる has no row)
