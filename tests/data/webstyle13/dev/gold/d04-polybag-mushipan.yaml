# Gold for d04-polybag-mushipan.txt (webstyle13, writer d: 防災 / 非常食 pages; written and annotated blind from the
# spec; CC0-1.0). Recipe data, steps `1.`.
id: d04-polybag-mushipan
recipe: d04-polybag-mushipan.txt
steps:
  - n: 1
    tasks:
      - [add, "U:ポリ袋", "F:ホットケーキミックス", "A:砂糖"]
      - [sprinkle, "U:袋"]            # ? 振り混ぜる: a compound, the first verb's row (rule 4) though the sense is shaking to mix (NOTES 9); 袋の口を持って: 持つ has no row, its 袋 attaches here (rule 5)
  - n: 2
    tasks:
      - [add, "F:牛乳|ロングライフ牛乳|ロングライフ牛乳（常温保存できるもの）", "A:サラダ油"]
      - [knead, "U:袋"]               # ? 袋の外から揉む: the bag coded on its clause; 粉っぽさがなくなるまで: a state
  - n: 3
    tasks:
      - [add, "F:レーズン"]
      - [knead, "S:軽く"]
      - [transfer, "F:生地", "U:袋"]  # ? 寄せる (section 3); 袋の底に: the bag as the place; 結ぶ has no row
    dropped: [comment]                # ※ a tip
  - n: 4
    tasks:
      - [add, "E:鍋", "A:水"]         # 半分ほど: a quantity
      - [boil, "U:耐熱皿", "E:カセットコンロ"]   # ? 沈める has no row: its plate attaches to the next task (rule 5)
  - n: 5
    tasks:
      - [add, "U:袋"]                 # ? the bag is the thing put in; no food named
      - [cover]
      - [parboil, "C:medium", "S:15分"]   # ゆでる; 弱めの中火 (section 3)
  - n: 6
    excluded: no-cooking              # ? a doneness check with a skewer (webstyle12 NOTES 8)
  - n: 7
    tasks:
      - [heat_off]
      - [transfer, "T:トング", "U:袋"]   # 取り出す
      - [rest, "S:5分"]               # 冷ます
      - [cut, "T:はさみ", "U:袋"]     # ? 切り開く (rule 4: 切る), of the bag
      - [cut]                         # 切り分ける; 食べやすく: not S
  - n: 8
    excluded: comment                 # ※ 水を節約 advice
