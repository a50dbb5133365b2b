# Gold for b05-ichigo-daifuku.txt (webstyle12, writer b: a bread and 和菓子 class handout; written and annotated blind
# from the spec; CC0-1.0). Recipe data, steps `1　` (digit and ideographic space); 求肥 made in a microwave.
id: b05-ichigo-daifuku
recipe: b05-ichigo-daifuku.txt
steps:
  - n: 1
    tasks:
      - [wash, "F:いちご"]
      - [trim]                        # ヘタを取る
      - [wipe, "T:キッチンペーパー", "S:しっかり"]   # 水気 not coded (rule 6)
  - n: 2
    tasks:
      - [cut, "F:白あん"]             # ? 6等分する (b01 7)
      - [wrap]                        # 包む; 先端を少し出すようにして: no row
  - n: 3
    tasks:
      - [add, "U:耐熱ボウル|ボウル", "F:白玉粉", "A:砂糖"]
      - [add, "A:水", "S:少しずつ"]   # 加えながら (rule 2)
      - [mix, "T:ゴムべら"]           # ダマがなくなるまで: a state
  - n: 4
    tasks:
      - [cover, "U:ラップ", "S:ふんわりと|ふんわり"]   # ラップをかける (webstyle11 NOTES 19)
      - [microwave, "E:電子レンジ", "S:1分30秒"]   # 電子レンジで加熱する; (600W): no code
  - n: 5
    tasks:
      - [transfer]                    # 取り出す
      - [mix, "T:ゴムべら", "S:よく"] # 水でぬらした: ぬらす has no row
      - [cover, "U:ラップ"]           # 再び not S
      - [microwave, "S:1分"]          # ? a bare 加熱する in a step of microwave work (webstyle11 NOTES 19)
  - n: 6
    tasks:
      - [mix, "S:よく"]               # もう一度 not S
      - [microwave, "S:30秒"]         # ? as step 5
    dropped: [comment]                # ※ a guide
  - n: 7
    tasks:
      - [transfer, "U:バット", "F:片栗粉|片栗粉（打ち粉用）"]   # 広げる
      - [transfer, "F:求肥"]          # 移す; 熱いうちに: no code
      - [sprinkle, "F:片栗粉|片栗粉（打ち粉用）"]   # まぶす; 上からも: no code
  - n: 8
    tasks:
      - [cut, "T:スケッパー"]         # ? 6等分する (b01 7)
      - [shape]                       # のばす; 手で: a body part; 直径8cm: a size
  - n: 9
    tasks:
      - [transfer, "F:求肥", "F:@2"]  # のせる; 求肥の中央に: a food as destination (rule 5); 2を (rule 10)
      - [wrap]                        # ? 寄せるようにして: a simile, no transfer; つまむ has no row
  - n: 10
    tasks:
      - [add, "U:カップ"]             # ? カップに入れる; 刷毛で払う: 払う (brush off) has no row, no task
  - n: 11
    excluded: comment                 # ※ eating and storage
