# Gold for t06-yaki-gyoza.txt (webstyle8, writer t: a translated foreign-cuisine site; written and annotated blind
# from the spec; CC0-1.0). One step a line numbered 「①」; dumplings (包む, 蒸し焼き, 羽根).
id: t06-yaki-gyoza
recipe: t06-yaki-gyoza.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:白菜"]
      - [knead, "A:塩|塩（白菜用）"]  # もみ込む
      - [rest, "S:10分"]
      - [wrap, "T:布巾|ふきん"]       # ? a cloth that holds the food to squeeze it is T (section 1)
      - [drain, "S:ぎゅっと"]         # 水気を絞る
    dropped: [comment]                # 〜がいちばん大切なポイントです
  - n: 2
    tasks:
      - [cut, "F:ニラ"]
  - n: 3
    tasks:
      - [add, "U:ボウル|ボール", "F:ひき肉|豚ひき肉", "A:醤油", "A:紹興酒", "A:ごま油", "A:オイスターソース", "F:ショウガ|ショウガ（すりおろし）"]   # group ★
      - [knead]                       # 練り混ぜる: first verb 練る (rule 4); ? 一方向に: a direction, not S
      - [add, "F:@1", "F:@2"]
      - [mix]                         # さらに: sequence word
    dropped: [comment]                # a remark on Chinese home cooking (〜こともあります), not an instruction
  - n: 4
    tasks:
      - [transfer, "F:皮|餃子の皮", "F:あん"]   # のせる; 皮の真ん中に: a food as destination (rule 5); あん: the filling
      - [spread, "A:水"]              # 塗る; ふち: a part
      - [wrap]                        # ひだを作りながら: 作る has no row
    dropped: [comment, comment]       # 〜と、形がきれい: advice; a warning
  - n: 5
    tasks:
      - [add, "E:フライパン", "A:サラダ油"]   # 油をひく
      - [transfer, "F:餃子"]          # 並べる; 丸く: a shape
      - [heat, "C:medium"]            # 中火にかける
      - [bake, "S:2分"]               # 焼き色がつくまで焼く: one bake; うすく qualifies the colour, not the bake
    dropped: [conditional]            # 鉄のフライパンの場合は…: 〜場合は (webstyle7 NOTES 5)
  - n: 6
    tasks:
      - [dissolve, "A:水", "F:薄力粉", "F:羽根の液|液"]   # ? 溶かした: a relative clause (rule 12), head noun 羽根の液
      - [pour, "F:羽根の液|液"]       # 回し入れる
      - [cover]                       # すぐに: not S
      - [bake, "C:medium", "S:6分"]   # ? 中火のまま: the heat level qualifies the bake
    dropped: [comment]                # a remark (〜だと…便利です)
  - n: 7
    tasks:
      # 水分がほとんどなくなったら: a state
      - [cover]                       # フタを取る
      - [pour, "A:ごま油"]            # 回しかける; （分量外）: an aside
      - [bake, "S:1〜2分"]            # 羽根がパリッとするまで: a state
  - n: 8
    tasks:
      - [transfer, "E:フライパン", "U:皿"]   # ? かぶせる (a plate over the pan) as 重ねる (rule 15)
      - [flip, "S:一気に"]
    dropped: [conditional, comment]   # 取れにくいときは…はがして: hangs on what is seen (はがす has no row either); eating: つけて召し上がれ
