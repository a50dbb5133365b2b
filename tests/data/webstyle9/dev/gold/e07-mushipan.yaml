# Gold for e07-mushipan.json (webstyle9, writer e: a school 家庭科 調理実習 handout; written and annotated blind from
# the spec; CC0-1.0). JSON-LD, recipeInstructions a list of plain strings, each one step (webstyle8 NOTES 1).
id: e07-mushipan
recipe: e07-mushipan.json
steps:
  - n: 1
    tasks:
      - [mix, "F:薄力粉", "F:ベーキングパウダー"]   # ? 合わせる (listed under mix); ベーキングパウダー typed F (a raising agent, not a seasoning)
      # ? ふるいでふるう has no row: no task, ふるい uncoded
  - n: 2
    tasks:
      - [crack, "U:ボウル", "F:卵"]   # 割りほぐす: a compound, the first verb 割る (rule 4)
      - [add, "A:砂糖"]
      - [mix, "T:泡立て器", "S:よく"]
      - [add, "F:牛乳", "A:油|サラダ油"]
      - [mix]
  - n: 3
    tasks:
      # ? ふるった粉: ふるう has no row, no task
      - [add, "F:粉|薄力粉"]
      - [mix, "T:ゴムべら", "S:さっくり"]   # 粉っぽさがなくなるまで: a state
    dropped: [comment]                # a warning; 練らない is negated
  - n: 4
    tasks:
      - [pour, "U:紙カップ", "F:生地"]   # 流し入れる; 7分目まで: a quantity; ? 紙カップ typed U
      - [sprinkle, "F:レーズン"]      # 散らす
  - n: 5
    tasks:
      - [add, "E:フライパン", "A:水"] # 1cmくらい: a quantity
      - [heat]                        # 火にかける
      - [boil]                        # 沸騰したら
      - [transfer, "U:紙カップ"]      # 並べる
  - n: 6
    tasks:
      - [wrap, "U:ふきん"]            # ? ふきんで包んだふた: a relative clause (rule 12); a cloth that wraps typed U (NOTES); ふた has no type
      - [cover]
      - [steam, "C:medium", "S:12分"]
    dropped: [conditional]            # 途中で水がなくなったら…足す: an action that hangs on what is seen
  - n: 7
    tasks:
      - [transfer]                    # 取り出す
      - [rest, "U:網"]                # 冷ます; 網の上で: a rack
    dropped: [no-cooking]             # the first sentence: a skewer check (できあがり)
  - n: 8
    excluded: no-cooking              # tasting and a worksheet
