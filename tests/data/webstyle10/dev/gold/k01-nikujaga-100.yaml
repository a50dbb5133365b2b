# Gold for k01-nikujaga-100.txt (webstyle10, writer k: a 給食 / 業務用 kitchen manual; written and annotated blind
# from the spec; CC0-1.0). Group 【A】 named by its mark in step 7.
id: k01-nikujaga-100
recipe: k01-nikujaga-100.txt
steps:
  - n: 1
    tasks:
      - [wash, "F:じゃがいも", "F:玉ねぎ", "F:にんじん", "A:流水"]   # ? 洗浄する as 洗う (rule 15); 下処理室で: a room, no code
      - [peel]                        # 皮をむく; the topic written once
  - n: 2
    tasks:
      - [cut, "F:じゃがいも"]         # 4つ切り, the verb shared (rule 4)
      - [cut, "F:玉ねぎ"]
      - [cut, "F:にんじん"]
      - [marinate, "F:じゃがいも", "A:水"]   # さらす; 〜ておく
  - n: 3
    tasks:
      - [cut, "F:しらたき"]
      - [parboil, "E:寸胴鍋", "S:3分"]   # 下茹でする
      - [drain, "U:ザル"]             # ザルにあげる
  - n: 4
    tasks:
      - [cut, "F:さやいんげん"]
      - [parboil, "E:鍋"]             # 別の: no code
      - [transfer, "A:冷水"]          # ? 冷水にとる: 取る into something
    dropped: [comment]                # ? ※水切り後、10℃以下で保管: a storage rule with no listed verb (水切り a noun)
  - n: 5
    tasks:
      - [heat, "E:回転釜", "C:high"]
      - [add, "A:油|サラダ油"]        # 油をひく
      - [stir_fry, "F:豚肉|豚肩ロース薄切り"]
      - [add, "F:玉ねぎ", "F:にんじん"]   # 肉の色が変わったら: a state
      - [stir_fry]                    # 炒め合わせる
  - n: 6
    tasks:
      - [drain, "F:じゃがいも"]       # 水気を切る (rule 6: 水気 not coded)
      - [add]
      - [stir_fry]                    # 全体に油が回るまで: a state
  - n: 7
    tasks:
      - [add, "A:だし汁", "A:砂糖", "A:しょうゆ", "A:みりん"]   # A: the group, in list order
      - [boil]                        # 沸騰したら (rule 3)
      - [skim]
  - n: 8
    tasks:
      - [heat, "C:medium"]            # 中火にする
      - [simmer, "S:20分"]
      - [flip, "S:2回", "S:大きく"]   # ? 返す of the contents of a kettle (turning over), the listed row; 途中で: not S
  - n: 9
    tasks:
      - [add, "F:しらたき"]
      - [simmer, "S:10分"]            # 煮込む; さらに: not S
  - n: 10
    excluded: no-cooking              # ? a core-temperature check and a record sheet (as skewer checks and worksheets)
  - n: 11
    tasks:
      - [heat_off]
      - [sprinkle, "F:さやいんげん"]  # 散らす
  - n: 12
    tasks:
      - [transfer, "U:食缶"]          # ? 配缶する (to portion into food cans) as 移す (rule 15); 食缶 typed U
    dropped: [comment]                # 注意：… a time limit
