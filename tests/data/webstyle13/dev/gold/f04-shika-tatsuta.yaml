# Gold for f04-shika-tatsuta.json (webstyle13, writer f: an angler's / hunter's blog; written and annotated blind from
# the spec; CC0-1.0). JSON-LD with `@type` an array (["Recipe"]) and an `@id`; HowToSteps `name`/`text`: the name is a
# title, not annotated (webstyle12 NOTES 1).
id: f04-shika-tatsuta
recipe: f04-shika-tatsuta.json
steps:
  - n: 1
    tasks:
      - [wash, "F:鹿肉|鹿ロース肉|鹿ロース肉（ジビエ）", "A:流水"]   # 洗い流す (rule 4); 表面の血: what a wash removes, not coded
      - [wipe, "T:キッチンペーパー"]
    dropped: [comment]
  - n: 2
    tasks:
      - [trim, "T:包丁", "S:丁寧に"]  # 筋と膜: parts removed, not coded (NOTES 14)
    dropped: [comment]
  - n: 3
    tasks:
      - [add, "U:ポリ袋", "F:肉|鹿ロース肉", "F:牛乳"]
      - [marinate, "E:冷蔵庫", "S:1時間"]   # 漬ける; 臭みを抜く: 抜く has no row
  - n: 4
    tasks:
      - [transfer]                    # 取り出す
      - [wash]                        # ? 牛乳を洗い流す: what is washed off is not coded (webstyle12 NOTES 23)
      - [cut]                         # そぎ切り; 1.5cm厚さ: a size
  - n: 5
    tasks:
      - [mix, "U:ボウル", "A:醤油", "A:酒", "F:おろし生姜", "F:おろしにんにく"]   # ? 合わせる: mix; ★ members
      - [add, "F:肉|鹿ロース肉"]
      - [knead, "S:よく"]             # 揉み込む
      - [rest, "S:15分"]
  - n: 6
    tasks:
      - [drain, "S:軽く"]             # 汁気を切る
      - [sprinkle, "F:片栗粉", "S:しっかり"]
  - n: 7
    tasks:
      - [heat, "A:揚げ油", "S:170℃"]
      - [add, "F:肉|鹿ロース肉"]
      - [deep_fry, "S:2分"]
    dropped: [comment]                # advice (〜ないのがポイント)
  - n: 8
    tasks:
      - [transfer, "U:網", "U:バット"]   # ? 網を置いたバット: 置く with a place (rule 11) in a relative clause (rule 12)
      - [transfer, "U:バット"]        # 取り出す
      - [rest, "S:3分"]               # 休ませる
      - [heat]                        # ? 余熱で火を通す: 火を通す is listed heat; 余熱 (residual heat) not coded
  - n: 9
    tasks:
      - [transfer, "U:器"]
      - [cut, "F:レモン"]             # くし形に切った (rule 12); a shape, not S
      - [serve, "F:レモン"]           # 添える
