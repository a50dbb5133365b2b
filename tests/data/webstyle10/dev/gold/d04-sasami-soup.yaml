# Gold for d04-sasami-soup.txt (webstyle10, writer d: a diet blog; written and annotated blind from the spec;
# CC0-1.0). Two 水 lines told apart by a bracket.
id: d04-sasami-soup
recipe: d04-sasami-soup.txt
steps:
  - n: 1
    tasks:
      - [trim, "F:ささみ|鶏ささみ"]   # 筋を取る
      - [cut]                         # そぎ切りにする
  - n: 2
    tasks:
      - [cut, "F:えのき"]             # 切り落とす (rule 4)
      - [cut]                         # 半分の長さ: a size
      - [mix]                         # ? ほぐす of a mushroom (separating): the listed mix row as written (webstyle9 NOTES 10)
  - n: 3
    tasks:
      - [add, "E:小鍋|鍋", "A:水", "A:鶏ガラスープの素"]
      - [heat]                        # 火にかける
      - [boil]                        # 沸騰したら
      - [add, "F:ささみ|鶏ささみ"]
  - n: 4
    tasks:
      - [skim]
      - [simmer, "C:low", "S:3分"]
    dropped: [comment]                # a warning (〜と…なるので注意)
  - n: 5
    tasks:
      - [add, "F:えのき", "A:しょうが|しょうが（チューブ）"]   # ? tube ginger typed A (webstyle9 NOTES 16)
      - [simmer, "S:1分"]
      - [season, "A:塩"]              # 味を調える
  - n: 6
    tasks:
      - [mix, "F:片栗粉", "A:水|水（片栗粉用）"]   # 溶く
      - [pour]                        # 回し入れる
      - [mix]                         # 混ぜながら (rule 2)
      - [simmer]                      # とろみがつくまで: a state
    dropped: [conditional]            # ? 〜人は省いてもOK: an option to leave out, no action of its own
  - n: 7
    tasks:
      - [mix, "F:卵"]                 # 溶く
      - [pour]                        # 流し入れる; 細く: not S
      - [heat_off]                    # ふんわり固まったら: a state (固まる has no row), its adverb not coded (rule 11)
  - n: 8
    tasks:
      - [transfer, "U:器"]
    dropped: [comment]                # ? a nutrition line after the 。
