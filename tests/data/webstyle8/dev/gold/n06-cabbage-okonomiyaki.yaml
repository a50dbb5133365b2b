# Gold for n06-cabbage-okonomiyaki.txt (webstyle8, writer n: an SNS post turned recipe; written and annotated blind
# from the spec; CC0-1.0). One step a line; a cabbage-only okonomiyaki.
id: n06-cabbage-okonomiyaki
recipe: n06-cabbage-okonomiyaki.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:キャベツ"]           # ? 粗みじん切り。: a noun, the verb left out
      - [cut, "F:芯|キャベツ"]        # ? 刻む; the core named alone, with its vegetable as alternative; 細かく: a size
      - [add]                         # 入れちゃう
  - n: 2
    tasks:
      - [add, "U:ボウル|ボール", "F:薄力粉", "A:水", "F:卵", "A:だし|顆粒だし"]
      - [mix, "T:泡立て器"]
  - n: 3
    tasks:
      - [add, "F:キャベツ", "F:天かす"]
      - [mix, "S:ざっくり"]           # 空気を入れるように: a simile
  - n: 4
    tasks:
      - [heat, "E:フライパン", "A:油|サラダ油"]   # 油を熱する
      - [transfer, "F:生地"]          # 広げる; 丸く: a shape
      - [cover]
      - [bake, "C:medium", "S:5分"]
  - n: 5
    tasks:
      - [flip, "T:フライ返し"]
    dropped: [comment]                # 押さないで (negated) ←これ大事
  - n: 6
    tasks:
      - [bake, "S:4分"]               # ふたしないで: negated
      - [transfer, "U:皿|お皿"]       # ? お皿へ。: the verb (移す) left out
  - n: 7
    tasks:
      - [pour, "A:ソース|お好み焼きソース", "A:マヨ|マヨネーズ", "F:かつお節", "F:青のり"]   # かける; the remark after the emoji is the same sentence
