# Gold for m7-kabocha-salad.txt (webstyle14, writer m: a 作り置き / meal-prep blogger; written and annotated blind from
# the spec; CC0-1.0). Recipe data, `1.`; microwave-heavy; a PFC line in the description.
id: m7-kabocha-salad
recipe: m7-kabocha-salad.txt
steps:
  - n: 1
    tasks:
      - [microwave, "E:レンジ", "F:かぼちゃ", "S:1分"]   # ? レンジにかける: a synonym of レンジで加熱する (rule 15); 丸ごと: not a code
      - [trim, "T:スプーン"]          # 種とワタを取り除き: parts removed, not coded (NOTES 14)
      - [cut]                         # 3cm角: a size
  - n: 2
    tasks:
      - [add, "U:耐熱ボウル|ボウル"]
      - [sprinkle, "A:水"]            # ふる; 大さじ1: a quantity
      - [cover, "U:ラップ", "S:ふんわり"]
      - [microwave, "E:レンジ", "S:5分"]
  - n: 3
    tasks:
      - [crush, "T:フォーク", "S:粗く"]   # ? 竹串がすっと通ったら: a state; 粗く of a crush read as S (webstyle13's 細かく)
  - n: 4
    tasks:
      - [cut, "F:玉ねぎ"]
      - [marinate, "A:水", "S:5分"]   # さらす
      - [drain, "S:よく"]             # 水気を絞る
  - n: 5
    tasks:
      - [cut, "F:ベーコン"]           # 1cm幅: a size
      - [transfer, "U:耐熱皿"]        # のせる
      - [microwave, "S:1分"]          # ? ラップなしで: no task; 加熱する in a microwave step (webstyle12 NOTES 19)
  - n: 6
    tasks:
      - [add, "F:@3", "F:玉ねぎ", "F:ベーコン", "A:マヨネーズ", "F:牛乳", "A:塩・こしょう"]   # 3に: the step's result as destination; 塩・こしょう one code
      - [mix]
  - n: 7
    tasks:
      - [add, "U:保存容器"]
      - [sprinkle, "F:パセリ|パセリ（みじん切り）"]   # fresh herbs are F
      - [mix]                         # ? 食べる前に一度混ぜてください: an instruction for later, kept as m3 7 (一度: not S)
    dropped: [comment]                # the shelf life (冷蔵で4日。)
