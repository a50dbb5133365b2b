id: 24-minestrone
recipe: 24-minestrone.html
# An HTML page: the recipe is the JSON-LD block; the visible list and the ※ paragraph are not read.
steps:
  - n: 1
    tasks:
      - [cut, "F:玉ねぎ", "F:にんじん", "F:セロリ", "F:キャベツ", "F:ベーコン"]   # 1cm角 is a size
      - [cut, "F:にんにく"]
  - n: 2
    tasks:
      - [add, "E:鍋", "A:オリーブオイル", "F:にんにく"]
      - [heat, "C:low"]
      - [add, "F:ベーコン", "F:玉ねぎ"]            # 香りが出たら is a state clause
      - [stir_fry, "C:medium"]
  - n: 3
    tasks:
      - [add, "F:にんじん", "F:セロリ", "F:キャベツ"]   # 透き通ってきたら is a state clause
      - [stir_fry, "S:3分"]
  - n: 4
    tasks:
      - [add, "F:トマト缶|カットトマト缶", "A:水", "A:コンソメ|コンソメ(顆粒)"]   # canned food is F
      - [heat, "C:high"]
      - [boil]
      - [heat, "C:low"]
      - [cover]
      - [simmer, "S:20分"]
  - n: 5
    tasks:
      - [season, "A:塩こしょう"]                   # 味をみて (tasting) gives no task
  - n: 6
    tasks:
      - [transfer, "U:器"]
      - [pour, "F:粉チーズ"]                      # かける; optional clause kept
