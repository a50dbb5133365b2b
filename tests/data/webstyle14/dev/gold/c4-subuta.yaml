# Gold for c4-subuta.txt (webstyle14, writer c: a retired 町中華 cook; written and annotated blind from the spec;
# CC0-1.0). Recipe data, `1.`; mark ＊, group 【甘酢】; 水溶き片栗粉 is one ingredient line (not a group).
id: c4-subuta
recipe: c4-subuta.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:豚肉|豚肩ロース肉（かたまり）|豚肩ロース肉"]   # 2cm角: a size
      - [knead, "A:醤油", "A:酒"]     # もみ込む; ＊ members
      - [rest, "S:10分"]
  - n: 2
    tasks:
      - [cut, "F:玉ねぎ"]             # くし切り (parallel, verb elided: rule 4)
      - [cut, "F:にんじん"]
      - [microwave, "E:レンジ", "S:2分"]   # レンジで加熱する
      - [trim, "F:ピーマン"]          # 種を取って
      - [cut]                         # ? 乱切り。 a noun ending with the verb elided, read as 乱切りにする
  - n: 3
    tasks:
      - [mix, "A:酢", "A:砂糖", "A:ケチャップ", "A:醤油", "A:水"]   # 【甘酢】の材料: the group's members
  - n: 4
    tasks:
      - [drain, "F:豚肉|豚肩ロース肉"]   # 汁気を切る
      - [sprinkle, "F:片栗粉"]        # まぶす
  - n: 5
    tasks:
      - [heat, "A:揚げ油", "S:170℃"]
      - [deep_fry, "F:豚肉|豚肩ロース肉", "S:4分"]
      - [transfer]                    # 取り出す
  - n: 6
    tasks:
      - [add, "A:油|揚げ油", "F:玉ねぎ", "F:にんじん", "F:ピーマン"]   # 同じ油に: the oil as destination
      - [deep_fry, "S:20秒"]          # ? 油通しする: no row, read as a brief 揚げる (rule 15); 20秒ほど
      - [transfer]                    # ? 引き上げる: a synonym of 取り上げる / 取り出す (rule 15); すぐ: not S
  - n: 7
    tasks:
      - [heat, "A:油|揚げ油", "S:190℃"]   # ? 油を190℃に上げる: a heat change (webstyle13 NOTES 12)
      - [transfer, "F:豚肉|豚肩ロース肉"]   # 戻す
      - [deep_fry, "S:30秒"]          # ? 二度揚げする: 揚げる as a compound noun + する
    dropped: [comment]
  - n: 8
    tasks:
      - [heat, "E:中華鍋", "C:high"]  # (なければフライパン): a bracketed alternative gives no codes (rule 1)
      - [add, "F:@3|甘酢"]            # 3の甘酢 (rule 10)
      - [boil]                        # 煮立てる
  - n: 9
    tasks:
      - [add, "F:水溶き片栗粉"]       # とろみをつける: no row
      - [add, "F:豚肉|豚肩ロース肉", "F:野菜"]
      - [mix, "E:鍋", "S:手早く"]     # ? 絡める; 鍋を振りながら: 振る plainly another sense, no task, its E attaches to the next task (rule 5); 手早く: an adverb of manner
  - n: 10
    tasks:
      - [transfer, "U:器"]
    dropped: [conditional]            # ? 好きなら…足すといい: an optional action on taste (rule 8; comment is the other candidate)
