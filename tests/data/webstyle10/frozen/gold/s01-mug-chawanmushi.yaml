# Gold for s01-mug-chawanmushi.txt (webstyle10, writer s: a single-portion ズボラ post; written and annotated blind
# from the spec; CC0-1.0).
id: s01-mug-chawanmushi
recipe: s01-mug-chawanmushi.txt
steps:
  - n: 1
    tasks:
      - [crack, "U:マグカップ", "F:卵"]   # 割る
      - [mix, "T:フォーク", "S:よーく|よく"]   # ? フォーク typed T
    dropped: [comment]                # 泡立てないように: negated advice
  - n: 2
    tasks:
      - [add, "A:水", "A:白だし"]
      - [mix]
  - n: 3
    tasks:
      - [cut, "F:かにかま"]           # ちぎる; 手で: no code
      - [add]
      - [add, "F:ほうれん草|冷凍ほうれん草"]   # a remark (凍ったままでOK) and an action in one sentence: kept
  - n: 4
    tasks:
      - [cover, "U:ラップ", "S:ふんわり"]   # ? ラップをかける as ラップをする
      - [microwave, "E:レンジ|電子レンジ", "S:6分"]   # チン; 200W: power, not S
    dropped: [comment]                # a reason and a tip
  - n: 5
    excluded: conditional             # 固まってなかったら…追加でチン
  - n: 6
    tasks:
      - [transfer, "E:レンジ|電子レンジ"]   # ? 出す (take out of the oven) as 取り出す (rule 15); レンジから: the source
      - [rest, "S:1分"]               # 置く with a duration; そのまま: no code; 完成 in the same sentence
    dropped: [comment]                # a warning
