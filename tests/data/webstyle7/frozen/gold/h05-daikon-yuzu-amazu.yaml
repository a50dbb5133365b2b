# Gold for h05-daikon-yuzu-amazu.txt (webstyle7, writer h: a busy parent's blog; written and annotated blind from
# the spec; CC0-1.0). One step a line; a pickle in a bag (Tohoku hint in the description).
id: h05-daikon-yuzu-amazu
recipe: h05-daikon-yuzu-amazu.txt
steps:
  - n: 1
    tasks:
      - [peel, "F:大根"]
      - [cut]
  - n: 2
    tasks:
      - [add, "U:ポリ袋", "F:大根", "A:塩"]
      - [sprinkle, "S:軽く"]        # ? ふる for shaking the bag: the listed row as written (webstyle6 NOTES 9b)
      - [rest, "S:15分"]
  - n: 3
    tasks:
      # 出てきた: a state verb
      - [cut]                       # ? 袋の端を切る: the listed verb on a bag corner (a part, not coded); 捨てる has no row
      - [drain, "F:大根", "S:ぎゅっと"]   # 絞る
  - n: 4
    tasks:
      - [trim, "F:ゆずの皮|ゆず"]   # ? そぎ取る: そぐ has no row, 取る (remove the pith) decides
      - [cut]                       # せん切り
  - n: 5
    tasks:
      - [add, "U:袋|ポリ袋", "F:@3", "A:酢", "A:砂糖", "A:赤唐辛子（輪切り）|赤唐辛子|唐辛子", "F:ゆずの皮|ゆず"]   # 3の袋 (rule 10); group ■
      - [knead]                     # もむ; 袋の上から only locates
      - [rest]                      # なじませる
  - n: 6
    tasks:
      - [marinate, "E:冷蔵庫", "S:半日以上|半日"]   # 空気を抜く, 結ぶ have no row
  - n: 7
    dropped: [conditional, comment] # tasting and a conditional add; a storage note
