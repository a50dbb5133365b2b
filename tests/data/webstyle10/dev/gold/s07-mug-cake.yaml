# Gold for s07-mug-cake.txt (webstyle10, writer s: a single-portion microwave post; written and annotated blind from
# the spec; CC0-1.0).
id: s07-mug-cake
recipe: s07-mug-cake.txt
steps:
  - n: 1
    tasks:
      - [add, "U:マグカップ", "A:サラダ油|油"]
      - [spread, "S:まんべんなく"]    # 塗る; 内側に: no code
    dropped: [comment]                # a reason
  - n: 2
    tasks:
      - [mix, "F:卵", "S:よく"]       # 溶く
      - [add, "U:マグ|マグカップ"]    # 半分だけ: a quantity
    dropped: [comment]                # ? a suggestion for the leftover egg (another dish)
  - n: 3
    tasks:
      - [add, "F:牛乳", "A:砂糖"]
      - [mix, "T:スプーン", "S:ぐるぐる"]   # ? ぐるぐる as S (webstyle9 NOTES 17 くるくる)
  - n: 4
    tasks:
      - [add, "F:ホットケーキミックス", "F:ココア|ココアパウダー"]
      - [mix]                         # 粉っぽさがなくなるまで: a state
    dropped: [comment]                # 混ぜすぎ注意: a warning
  - n: 5
    tasks:
      - [crack, "F:板チョコ"]         # ? 割る of chocolate (breaking a bar): the listed crack row as written (webstyle9 NOTES 10)
      # ? 押し込む (push in) has no row: no task
  - n: 6
    tasks:
      - [microwave, "S:1分30秒"]      # チン; ラップはしないで: negated, no cover; 600W not S
  - n: 7
    dropped: [no-cooking, conditional]   # a skewer check (止める the oven: no row); ついてきたら…追加してね
  - n: 8
    tasks:
      - [rest, "S:1分"]               # ? 1分ほど置いて粗熱を取る: 置く with a duration, and 粗熱を取る restating it (rule 2a): one task
    dropped: [conditional]            # ? 〜てもいいし…てもいい: two optional ways to serve
