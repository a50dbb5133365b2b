# Gold for v04-kabocha-mushipan.txt (webstyle10, writer v: an allergy-friendly recipe site; written and annotated
# blind from the spec; CC0-1.0).
id: v04-kabocha-mushipan
recipe: v04-kabocha-mushipan.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:かぼちゃ|かぼちゃ（皮をのぞいて）"]   # 2cm角: a size
      - [add, "U:耐熱容器"]
      - [cover, "U:ラップ", "S:ふんわり"]
      - [microwave, "E:電子レンジ", "S:2分半"]   # the bracketed 600W gives no codes
  - n: 2
    tasks:
      - [crush, "T:フォーク"]         # つぶす; ? なめらかに: a result, not S (as きれいに, webstyle9 NOTES 17); 熱いうちに: a state
  - n: 3
    tasks:
      - [add, "F:豆乳", "S:少しずつ"]
      - [mix]                         # 混ぜながら… the chain: add while mixing, text order
      - [add, "A:てんさい糖", "A:植物油"]   # てんさい糖 (a sugar) typed A
      - [mix]                         # さらに: not S
  - n: 4
    tasks:
      - [add, "F:米粉", "F:ベーキングパウダー"]
      - [mix, "T:泡立て器"]           # 粉が見えなくなるまで: a state
    dropped: [comment]                # reassurance
  - n: 5
    tasks:
      - [pour, "U:シリコンカップ", "F:生地"]   # 流し入れる; 8分目まで: a quantity; ? シリコンカップ typed U
  - n: 6
    tasks:
      - [add, "E:フライパン", "A:水|水（蒸し用）"]   # 深さ1cmほど: a quantity
      - [transfer, "U:ふきん"]        # 敷く (a cloth laid under the cups: U)
      - [transfer, "U:カップ|シリコンカップ"]   # 並べる
  - n: 7
    tasks:
      - [cover]
      - [heat, "C:medium"]            # 中火にかける
      - [boil]                        # 沸騰したら
      - [steam, "C:medium", "S:12分"] # 弱めの中火
  - n: 8
    excluded: no-cooking              # a skewer check
  - n: 9
    tasks:
      - [cover]                       # ふたを取る
      - [rest]                        # 粗熱を取る
    dropped: [comment]                # 〜ておくと安心です: advice after the fact (rule 8)
  - n: 10
    excluded: comment                 # ? storage of leftovers (〜分は…冷凍して): a storage note, not the dish's procedure (webstyle9 NOTES 5)
