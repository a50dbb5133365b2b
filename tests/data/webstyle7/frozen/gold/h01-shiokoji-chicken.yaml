# Gold for h01-shiokoji-chicken.txt (webstyle7, writer h: a busy parent's blog; written and annotated blind from the
# spec; CC0-1.0). Steps are blocks numbered 「1.」, each line ends a sentence; make-ahead in a bag; Kansai hints.
id: h01-shiokoji-chicken
recipe: h01-shiokoji-chicken.txt
steps:
  - n: 1
    tasks:
      - [trim, "F:鶏むね肉|鶏肉"]   # ? 皮を取る read as trim (取る of a part), not peel
      - [cut]                       # そぎ切り: a cut style
    dropped: [comment]              # aside; its 切る and 洗う are hypothetical
  - n: 2
    tasks:
      - [add, "U:ポリ袋", "F:鶏肉|鶏むね肉", "A:塩麹|麹", "F:おろししょうが|おろししょうが（チューブ）", "A:砂糖"]   # ? 塩麹 typed A (a seasoning)
      - [knead, "S:よ〜く|よく"]    # もみ込む; 袋の上から only locates
      - [rest, "E:冷蔵庫", "S:ひと晩|一晩"]   # おく with a duration (rule 11); 空気を抜く, しばる have no row
  - n: 3
    tasks:
      # ? 焼くときは: a later act, not performed now (webstyle6 NOTES 9)
      - [add, "E:フライパン", "A:サラダ油"]   # 油をひく
      - [heat, "C:medium"]
      - [transfer, "F:鶏肉|鶏むね肉"]   # 並べる
    dropped: [comment]              # ? a line wholly in brackets is an aside (NOTES), though it names ぬぐう and 並べる
  - n: 4
    tasks:
      - [bake]                      # 焼き色がついたら after a transfer: a task (webstyle6 NOTES 10)
      - [flip]
      - [cover]
      - [bake, "C:low", "S:4〜5分"] # 蒸し焼きにする
  - n: 5
    tasks:
      - [transfer, "U:お皿|皿"]
      - [serve, "F:ベビーリーフ"]   # 添えたら完成
    dropped: [conditional, comment, comment, reference]   # 〜ときは (an option); a question; a wish; a link line (rule 16)
