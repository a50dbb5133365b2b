# Gold for d03-alpha-zosui.txt (webstyle13, writer d: 防災 / 非常食 pages; written and annotated blind from the spec;
# CC0-1.0). Recipe data, steps `1.`; a ※ line in the description (not annotated).
id: d03-alpha-zosui
recipe: d03-alpha-zosui.txt
steps:
  - n: 1
    tasks:
      - [add, "E:鍋", "A:水"]
      - [boil, "E:カセットコンロ"]    # カセットコンロで沸かす
    dropped: [comment]
  - n: 2
    tasks:
      - [add, "A:顆粒だし", "F:乾燥わかめ"]   # 沸騰したら: restates the boil just instructed, across the step boundary (rule 13)
  - n: 3
    tasks:
      - [transfer, "U:袋", "T:スプーン"]   # ? 取り出す of the spoon packed in the bag; 開ける has no row, its 袋 attaches to the next task (rule 5)
      - [trim]                        # ? 脱酸素剤を取り除く: 取り除く as written (trim), the packet not coded (NOTES 14)
  - n: 4
    tasks:
      - [add, "F:アルファ米|アルファ米（白飯）", "E:鍋"]
      - [mix]                         # ほぐす
      - [boil]                        # 煮立ったら: another operation in between, a task again (rule 13)
      - [heat, "C:low"]
  - n: 5
    tasks:
      - [pour, "F:溶き卵|卵"]   # 回し入れる
      - [cover]
      - [heat_off]
  - n: 6
    tasks:
      - [rest, "S:5分"]               # ? 置いて蒸らす: one act (rule 2a, webstyle12 NOTES 17)
  - n: 7
    tasks:
      - [season, "A:塩"]              # 味をみる gives no task (rule 8)
  - n: 8
    tasks:
      - [transfer, "U:器"]
      - [sprinkle, "F:小ねぎ|小ねぎ（あれば）"]   # 散らす
    dropped: [comment]
