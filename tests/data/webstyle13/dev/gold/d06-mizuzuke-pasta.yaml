# Gold for d06-mizuzuke-pasta.txt (webstyle13, writer d: 防災 / 非常食 pages; written and annotated blind from the spec;
# CC0-1.0). Recipe data, steps `1.`.
id: d06-mizuzuke-pasta
recipe: d06-mizuzuke-pasta.txt
steps:
  - n: 1
    tasks:
      - [add, "U:保存袋", "F:スパゲッティ|スパゲッティ（1.6mm）"]   # 折る has no row; 半分に: a size
      - [pour, "A:水|水（漬け水）"]
      - [marinate, "S:1時間30分"]     # 漬けておく
    dropped: [comment]
  - n: 2
    tasks:
      - [add, "E:フライパン", "A:油"] # ? ツナ缶の油: the oil of the can, typed A; だけ: not S
      - [heat, "E:カセットコンロ", "C:medium"]   # 温める
  - n: 3
    tasks:
      - [add, "F:トマト缶|カットトマト缶", "F:ツナ|ツナ缶|ツナ缶（油漬け）"]   # canned foods are F (section 1)
      - [boil]                        # 煮立ったら (rule 3)
      - [simmer, "C:low", "S:3分"]    # 煮詰める
  - n: 4
    tasks:
      - [drain, "F:@1|スパゲッティ"]  # 1のスパゲッティ (rule 10); 水気 not coded
      - [add]                         # ? the object is the drained pasta, named once (NOTES 13)
    dropped: [comment]                # a negated instruction (捨てないこと)
  - n: 5
    tasks:
      - [add, "F:漬け水|水|水（漬け水）"]   # ? 漬け水: the recipe's own soaking liquid, F like 漬け汁 (section 1); 大さじ4: a quantity
      - [stir_fry, "C:high", "S:1分"] # 炒め合わせる
  - n: 6
    tasks:
      - [season, "A:塩"]
      - [heat_off]
  - n: 7
    tasks:
      - [transfer, "U:器"]
      - [sprinkle, "F:粉チーズ"]      # cheese is F
  - n: 8
    excluded: comment                 # ※ notes on saving gas and water
