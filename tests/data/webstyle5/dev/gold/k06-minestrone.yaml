# Gold for k06-minestrone.html (webstyle5, writer k: video-recipe / curation site; written and annotated blind from
# the spec; CC0-1.0). HTML page with a schema.org Recipe in JSON-LD: one step per HowToStep, numbered from 1 in
# order (NOTES 1); the body outside the JSON-LD (ポイント, related link) is not annotated.
id: k06-minestrone
recipe: k06-minestrone.html
steps:
  - n: 1
    tasks:
      - [cut, "F:ベーコン"]
      - [cut, "F:玉ねぎ", "F:にんじん", "F:セロリ", "F:じゃがいも"]   # one verb over a list: one task
      - [cut, "F:キャベツ"]
      - [cut, "F:にんにく"]
  - n: 2
    tasks:
      - [add, "E:鍋", "A:オリーブオイル", "F:にんにく"]
      - [heat, "C:low"]            # 弱火にかける
      # aroma clause: state
      - [add, "F:ベーコン", "F:玉ねぎ", "F:にんじん", "F:セロリ"]
      - [stir_fry, "C:medium", "S:3分"]
  - n: 3
    tasks:
      - [add, "F:じゃがいも", "F:キャベツ"]
      - [stir_fry, "S:さっと"]
      - [add, "F:カットトマト缶|トマト缶", "A:水", "A:コンソメ顆粒|コンソメ"]   # canned food is F (section 1)
  - n: 4
    tasks:
      - [boil]
      - [skim]
      - [cover]
      - [simmer, "C:low", "S:15分"]
  - n: 5
    tasks:
      # becomes-soft clause (〜になる): state; tasting (味をみる) gives no task (rule 8)
      - [season, "A:塩こしょう"]
  - n: 6
    tasks:
      - [transfer, "U:器"]
      - [pour, "F:粉チーズ"]       # かける is pour (section 3); the optional clause is kept (rule 8)
