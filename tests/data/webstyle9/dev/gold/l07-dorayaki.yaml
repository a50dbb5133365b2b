# Gold for l07-dorayaki.txt (webstyle9, writer l: a live cooking-class stream, transcribed; written and annotated
# blind from the spec; CC0-1.0). A children's online class; questions and praise to the children, a corrected
# quantity (step 3), a hot plate.
id: l07-dorayaki
recipe: l07-dorayaki.txt
steps:
  - n: 1
    tasks:
      # ? はい、みんな卵はボウルに割れたかな？: a question to the children (割れる: could you crack), a comment
      - [crack]                       # ? 割れたら: a temporal clause of a listed operation (rules 3, 14); nothing instructed before it to restate (rule 13)
      - [add, "A:砂糖", "A:はちみつ"] # はちみつ is A (section 1)
      - [mix, "T:泡立て器"]           # もったりするまで: a state
    dropped: [comment]                # the question
  - n: 2
    tasks:
      # ? ふるう has no row: no task
      - [add, "F:薄力粉", "F:ベーキングパウダー"]
    dropped: [comment]                # ? the second sentence: ぐるぐる混ぜないで (negated), すくうように (no row), praise
  - n: 3
    tasks:
      - [add, "A:水"]                 # 小さじ、じゃなくて大さじ3: a corrected quantity, no code
      - [mix]                         # なめらかになるまで: a state
      - [cover]                       # ラップをする
      - [rest, "S:15分"]              # 休ませる
  - n: 4
    tasks:
      - [heat, "E:ホットプレート", "S:160℃"]
      - [spread, "T:キッチンペーパー", "A:油|サラダ油"]   # 塗る; 薄く: not S
  - n: 5
    tasks:
      - [pour, "T:お玉", "F:生地"]    # 流す; 丸く: a shape
      # 表面にぷつぷつ穴があいてきたら: a state
      - [flip, "T:フライ返し"]
    dropped: [comment]                # ? 裏は30秒くらいでいいよ: a guide with no verb of its own
  - n: 6
    tasks:
      # 焼けたら: ? the first bake is never instructed in words; 焼ける (intransitive) of bake read as a task (rule 14)
      - [bake]
      - [transfer, "U:お皿|皿"]       # 取る into something
      - [cover, "U:ふきん"]           # ? ふきんをかける read as ラップをする (webstyle8 NOTES 11a); a cloth that covers typed U (section 1, by use)
    dropped: [comment]                # ? 全部焼けるまでくり返してね: くり返す has no row
  - n: 7
    tasks:
      - [wrap, "F:あんこ|つぶあん"]   # はさむ; 2枚1組にして: no row
    dropped: [conditional]            # an alternative filling (〜でもおいしいよ)
