# Gold for d01-polybag-rice.txt (webstyle13, writer d: 防災 / 非常食 pages; written and annotated blind from the spec;
# CC0-1.0). Recipe data, steps `1.`, ※ notes inside steps.
id: d01-polybag-rice
recipe: d01-polybag-rice.txt
steps:
  - n: 1
    tasks:
      - [add, "U:ポリ袋", "F:無洗米", "A:水"]
    dropped: [comment]                # a ※ note of reason
  - n: 2
    tasks:
      - [rest, "U:袋", "S:しっかり", "S:30分"]   # ? 抜く, 結ぶ and 吸水させる have no row: the 袋 and しっかり of their clause attach to the next task (rule 5, NOTES 20); 置く with a duration (rule 11)
  - n: 3
    tasks:
      - [transfer, "E:カセットコンロ", "E:鍋"]   # ? のせる of the pot onto the stove; カセットコンロ typed E (a heater)
      - [transfer, "E:鍋", "U:耐熱皿"]   # ? 鍋の底に…敷く (things): a plate laid in the pot
      - [add, "E:鍋", "A:水"]
    dropped: [comment]                # a ※ warning
  - n: 4
    tasks:
      - [heat]                        # 火にかける
      - [boil]                        # 沸騰させる
      - [add, "U:袋", "F:@2", "S:静かに"]   # 2の袋: a container named with a reference (rule 10)
  - n: 5
    tasks:
      - [heat, "C:medium", "S:20分"]  # ? 加熱する of the pot on the stove (not a microwave)
    dropped: [conditional]            # ? 浮いてきたら…沈める: 沈める has no row; a correction that depends on what is seen
  - n: 6
    tasks:
      - [heat_off]
      - [rest, "S:10分"]              # 蒸らす; そのまま: not S
    dropped: [comment]
  - n: 7
    tasks:
      - [transfer, "T:トング", "U:袋"]   # ? 取り出す; the bag is what is taken out
      - [cut, "T:はさみ"]             # 口を切る
      - [transfer, "U:器"]            # 移す
    dropped: [comment]                # 〜ば…出ません: a tip (かぶせる has no row)
  - n: 8
    excluded: comment                 # ※ safety lines (換気, 火の元)
