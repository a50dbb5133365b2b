# Gold for e05-tsukeawase.html (webstyle9, writer e: a school 家庭科 調理実習 handout; written and annotated blind
# from the spec; CC0-1.0). HTML with JSON-LD; two HowToSections, steps numbered 1…8 across them (webstyle8 NOTES 1);
# the HTML body is not annotated.
id: e05-tsukeawase
recipe: e05-tsukeawase.html
steps:
  - n: 1
    tasks:
      - [peel, "F:じゃがいも", "T:ピーラー"]   # 皮をむく; ? ピーラー typed T (a hand tool)
      - [trim, "T:包丁"]              # 芽を取り除く; 角で: no code
      - [cut]                         # 4つに
      - [marinate, "A:水"]            # さらす
  - n: 2
    tasks:
      - [add, "E:鍋", "F:じゃがいも", "A:水"]   # かぶるくらいの: a quantity
      - [cover]
      - [parboil, "C:medium"]
    dropped: [no-cooking]             # a skewer check
  - n: 3
    tasks:
      - [cover]                       # ? ふたを少しずらす (to pour off water) read as 蓋をする (webstyle8 NOTES 11a)
      # ? 湯を捨てる: 捨てる has no row (not 湯を切る by wording)
    dropped: [comment]                # a warning
  - n: 4
    tasks:
      - [heat, "C:medium"]            # 中火にかける; 再び: not S
      # ? 鍋をゆする, 水分をとばす, 粉をふかせる: no rows (飛ばす is boil only for alcohol)
      - [sprinkle, "A:塩"]
      - [heat_off]
  - n: 5
    tasks:
      - [peel, "F:にんじん"]
      - [cut]                         # 輪切り; 1cm厚さ: a size
      - [cut]                         # ? 面取りをする (bevelling the edges) read as a cut
  - n: 6
    tasks:
      - [add, "E:小鍋|鍋", "F:にんじん", "A:水", "A:バター", "A:砂糖", "A:塩|塩（グラッセ用）"]
      - [heat, "C:medium"]
  - n: 7
    tasks:
      - [boil]                        # 煮立ったら
      - [heat, "C:low"]
      - [mix, "S:ときどき|時々"]      # ? ときどき as 時々 (rule 7)
      - [simmer, "S:10分"]            # 汁気がなくなるまで: a state; ほど dropped
  - n: 8
    tasks:
      - [transfer, "U:皿"]            # ハンバーグの皿: a container named by a dish, the U word
    dropped: [conditional]            # ? 時間があまった班は…ふいておこう: an option for some groups, and cleaning
