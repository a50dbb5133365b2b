# Gold for y7-kabocha-muffin.txt (webstyle14, writer y: a 薬膳 blogger; written and annotated blind from the spec;
# CC0-1.0). Recipe data, `1.`; group 【粉類】 named 「粉類」 in step 6.
id: y7-kabocha-muffin
recipe: y7-kabocha-muffin.txt
steps:
  - n: 1
    tasks:
      - [heat, "E:オーブン", "C:preheat", "S:180℃"]   # ? 予熱する (webstyle12 NOTES 20; puripuri-6 3 writes no C code: NOTES 12)
      - [transfer, "U:マフィン型|型", "U:紙カップ"]   # ? 敷く (things); the paper cups that line the tin read as U, like クッキングシート
  - n: 2
    tasks:
      - [trim, "F:かぼちゃ"]          # 種とワタを取って
      - [cut]                         # ひと口大: a size
      - [add, "U:耐熱容器"]
      - [cover, "U:ラップ", "S:ふんわり"]   # ラップをする
      - [microwave, "E:レンジ", "S:4分"]    # （600W）: an aside
  - n: 3
    tasks:
      - [crush, "T:フォーク"]         # ? つぶす; なめらかに: the result, not an adverb of manner (not S)
  - n: 4
    tasks:
      - [trim, "F:なつめ|なつめ（乾燥）"]   # 種を取って
      - [cut]                         # 刻む; 細かく: a size (rule 7)
  - n: 5
    tasks:
      - [add, "U:ボウル", "F:卵", "A:きび砂糖"]
      - [mix, "T:泡立て器", "S:よく"]
      - [add, "A:米油", "F:豆乳"]     # ? の順に: not S; soy milk read as milk (F)
      - [mix]                         # その都度: not S (webstyle13 NOTES 24)
  - n: 6
    tasks:
      - [add, "F:@3|かぼちゃ"]        # 3のかぼちゃ (rule 10)
      - [mix]
      - [mix, "F:米粉", "F:ベーキングパウダー", "A:シナモン"]   # ? 粉類を合わせて: the group's members
      - [add]                         # ? ふるい入れる: ふるう has no row, read by the second verb (webstyle13 NOTES 9)
      - [mix, "T:ゴムべら", "S:さっくり"]
  - n: 7
    tasks:
      - [mix, "F:なつめ|なつめ（乾燥）"]   # ? 混ぜ込む: the first verb, mix (rule 4); 半量: not S
      - [pour, "U:型|マフィン型"]     # 流し入れる; 等分に: not S
      - [transfer, "F:なつめ|なつめ（乾燥）"]   # のせる; 残りの: not a code
  - n: 8
    tasks:
      - [bake, "E:オーブン", "S:180℃", "S:20〜22分"]
    dropped: [no-cooking]             # a doneness check with a skewer (webstyle12 NOTES 8)
  - n: 9
    tasks:
      - [rest, "U:型|マフィン型", "U:ケーキクーラー"]   # ? 冷ます; 型から出して: 出す has no row (webstyle13 NOTES 12), its U attaches to the next task (rule 5); ケーキクーラーの上で: the place
    dropped: [comment]                # ? 〜ば…保存できます: a storage tip (webstyle13 NOTES 8)
