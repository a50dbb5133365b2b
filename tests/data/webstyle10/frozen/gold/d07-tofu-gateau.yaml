# Gold for d07-tofu-gateau.txt (webstyle10, writer d: a low-carb sweets blog; written and annotated blind from the
# spec; CC0-1.0).
id: d07-tofu-gateau
recipe: d07-tofu-gateau.txt
steps:
  - n: 1
    tasks:
      - [wrap, "F:豆腐|絹ごし豆腐", "T:キッチンペーパー"]   # 包む
      - [rest, "S:15分"]              # 置く with a duration
      - [drain, "S:軽く"]             # ? 水切りする as 水を切る
  - n: 2
    tasks:
      - [cut, "F:チョコ|高カカオチョコレート|高カカオチョコレート（86%）"]   # 刻む; 細かく: not S; chocolate typed F
      - [add, "F:豆乳|無調整豆乳", "U:耐熱ボウル|ボウル"]   # ? 〜と一緒に: the topic チョコ coded on the chain's first task only (webstyle9 NOTES 14)
      - [microwave, "E:レンジ|電子レンジ", "S:40秒"]
      - [dissolve]                    # 溶かす
  - n: 3
    tasks:
      - [add, "U:ボウル", "F:豆腐|絹ごし豆腐"]   # 別の: no code
      - [mix, "T:泡立て器"]           # なめらかになるまで: a state
  - n: 4
    tasks:
      - [add, "F:卵", "A:ラカント"]
      - [mix, "S:よく"]
      - [add, "F:@2|チョコ|高カカオチョコレート"]   # 2のチョコ (rule 10)
      - [mix]
  - n: 5
    tasks:
      - [add, "F:ココア|純ココア", "F:おからパウダー"]   # ? ふるい入れる: ふるう has no row, read as add (webstyle9 NOTES 11); cocoa typed F (a powder)
      - [mix, "T:ゴムべら"]
  - n: 6
    tasks:
      - [transfer, "U:クッキングシート", "U:耐熱容器"]   # 敷いた: a relative clause (rule 12), the sheet lining typed U
      - [pour, "U:耐熱容器"]          # 流し入れる; ならす has no row
  - n: 7
    excluded: comment                 # ? 落とす (tapping the dish down) is not the listed drop-into sense; 空気を抜く has no row
  - n: 8
    tasks:
      - [cover, "U:ラップ", "S:ふんわり"]
      - [microwave, "E:レンジ|電子レンジ", "S:3分"]
    dropped: [conditional]            # 〜ければ…追加
  - n: 9
    tasks:
      - [cover, "U:ラップ"]           # ? ラップを外す as 蓋を取る (webstyle9 NOTES 10: 落としぶたを取る)
      - [rest]                        # 粗熱を取る
      - [rest, "E:冷蔵庫", "S:2時間以上|2時間"]   # ? 冷やす: another act than cooling to room temperature (a second place), a task of its own (NOTES)
  - n: 10
    tasks:
      - [cut]                         # 8等分に切る: 切る is cut (the size not coded)
    dropped: [comment]                # ? a nutrition line
