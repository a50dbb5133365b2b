# Gold for b01-butterroll.txt (webstyle12, writer b: a bread and 和菓子 class handout; written and annotated blind from
# the spec; CC0-1.0). Recipe data, steps `1.`; ※ notes inside steps; temperatures and times.
id: b01-butterroll
recipe: b01-butterroll.txt
steps:
  - n: 1
    tasks:
      - [add, "U:ボウル", "F:強力粉", "A:砂糖", "A:塩", "F:スキムミルク"]   # skim milk powder typed F (milk)
      - [mix, "T:泡立て器", "S:軽く"]
      - [add, "F:ドライイースト"]     # ? 〜こと: the handout's instruction; 離して has no row; yeast typed F (like ベーキングパウダー/重曹, webstyle11)
  - n: 2
    tasks:
      - [add, "A:ぬるま湯|ぬるま湯（35℃）", "F:溶き卵"]
      - [mix, "T:ゴムべら"]           # 粉気がなくなるまで: a state
      - [shape]                       # ? ひとまとめにする read as まとめる (webstyle11)
  - n: 3
    tasks:
      - [transfer, "U:こね台"]        # ? 取り出す; a kneading board typed U (where things go)
      - [knead, "S:10分"]             # 捏ねる; 押し出すように: a simile, no task
    dropped: [comment]                # ※ a guide to the state
  - n: 4
    tasks:
      - [wrap, "A:バター|無塩バター", "F:生地"]   # 包み込む (rule 4: 包む); 生地で: the wrapping food coded
      - [knead, "S:5分"]              # ? さらに not S; のばせるようにする: a purpose, no task
  - n: 5
    tasks:
      - [shape, "F:生地"]             # 丸める
      - [add, "U:ボウル"]
      - [cover, "U:ラップ"]           # ラップをする
      - [rest, "S:30℃", "S:40分"]     # ? 一次発酵させる read as letting stand (rule 15: 置く for a time / 寝かせる); the bracket gives no codes
  - n: 6
    excluded: no-cooking              # ? the finger test: a check (webstyle11 NOTES 10)
  - n: 7
    tasks:
      - [cut, "T:スケッパー"]         # ? 8等分する with a scraper read as cutting; 押さえる, ガスを抜く have no row (their food not coded, rule 2b)
      - [shape]                       # 丸め直す (rule 4: 丸める)
      - [cover, "U:濡れ布巾"]         # ? 布巾をかける read as cover (webstyle11 o05 7); a cloth covering typed U
      - [rest, "S:15分"]              # 休ませる; （ベンチタイム）: no codes
  - n: 8
    tasks:
      - [shape, "F:生地"]             # ? 手で転がして涙型にする: 転がす (mix) plainly in the sense of shaping (NOTES)
      - [shape, "T:めん棒"]           # のばす; 長さ20cm: a size
      - [wrap]                        # 巻く; 太い方から: no code
      - [transfer, "U:天板"]          # 並べる; 巻き終わりを下にして: no code
  - n: 9
    tasks:
      - [rest, "S:35℃", "S:30分"]     # ? 二次発酵させる (as step 5)
      - [heat, "E:オーブン", "C:preheat", "S:200℃"]   # 予熱しておく; この間に: no code
  - n: 10
    tasks:
      - [spread, "T:刷毛", "F:溶き卵|溶き卵（仕上げ用）"]   # ? 塗る; 刷毛 typed T
      - [bake, "E:オーブン", "S:200℃", "S:10〜12分"]
  - n: 11
    tasks:
      - [transfer, "U:網"]            # のせる; 焼き上がったら restates the bake (rule 13)
      - [rest]                        # 冷ます
    dropped: [comment]                # ※ a warning (a negation)
