# Gold for y4-yamaimo-yaki.txt (webstyle14, writer y: a 薬膳 blogger; written and annotated blind from the spec;
# CC0-1.0). Recipe data, `1.`; group 【A】 ended by a blank line.
id: y4-yamaimo-yaki
recipe: y4-yamaimo-yaki.txt
steps:
  - n: 1
    tasks:
      - [peel, "F:長芋", "T:ピーラー"]
      - [marinate, "A:酢水", "S:5分"] # ? さらす; vinegared water read as a water (A)
  - n: 2
    tasks:
      - [wipe]                        # 水気を拭き
      - [add, "U:ポリ袋"]
      - [crush, "T:麺棒", "S:粗く"]   # ? 叩く has no row, its T attaches to the next task (rule 5); 粗く of a crush read as S
  - n: 3
    tasks:
      - [add, "U:ボウル", "F:@2", "F:卵", "F:かつお節", "A:醤油", "A:だし", "A:塩"]   # ? A's members; bonito flakes read as a food (F)
      - [mix, "S:よく"]
  - n: 4
    tasks:
      - [heat, "E:フライパン", "A:サラダ油", "C:medium"]   # 小さめの: not a code
      - [pour, "F:@3"]                # 流し入れる; ならす has no row
  - n: 5
    tasks:
      - [cover]                       # 蓋をする
      - [bake, "C:low", "S:6分"]
      - [flip, "U:皿"]                # ? 焼き色がついたら restates the bake (rule 2a); かぶせる has no row, its U attaches to the next task (rule 5)
  - n: 6
    tasks:
      - [transfer, "E:フライパン"]    # 戻す; すべらせる has no row
      - [cover]
      - [bake, "S:4分"]               # さらに: not S
  - n: 7
    tasks:
      - [transfer, "U:器"]
      - [sprinkle, "F:青のり"]        # ? dried seaweed flakes read as a food (F), not a dried herb
    dropped: [comment]
  - n: 8
    excluded: conditional             # お好みで (rule 8)
