# Gold for s03-kinpira-gobo.txt (webstyle5, writer s: co-op page; written and annotated blind from the spec; CC0-1.0).
# Each line is a step; (1) with no space after it.
id: s03-kinpira-gobo
recipe: s03-kinpira-gobo.txt
steps:
  - n: 1
    tasks:
      - [peel, "F:ごぼう"]         # ? 皮をこそげる (scrape the skin off) read as the peel operation (rule 15)
      - [cut]
      - [marinate, "A:水", "S:5分"]
      - [drain]
      - [cut, "F:にんじん"]        # 同じ大きさに: size, not S
  - n: 2
    tasks:
      - [trim, "A:赤唐辛子"]       # 種を除く; chilli is A (section 1)
      - [cut]
  - n: 3
    tasks:
      - [add, "E:フライパン", "A:ごま油", "A:赤唐辛子"]
      - [heat, "C:medium"]         # 中火にかける
      - [add, "F:@1"]
      - [stir_fry, "S:3〜4分"]
  - n: 4
    tasks:
      # softened clause: state
      - [add, "A:砂糖", "A:しょうゆ", "A:みりん", "A:酒"]   # group 【A】
      - [stir_fry]                 # ? 炒め煮にする read as its first verb (NOTES 10); the until clause is a state clause
  - n: 5
    tasks:
      - [heat_off]
      - [sprinkle, "F:白いりごま"] # sesame is F
      - [mix, "S:ざっと"]
  - n: 6
    tasks:
      - [transfer, "U:器"]
    dropped: [conditional]         # 〜場合は: the storing step is optional (NOTES 6)
