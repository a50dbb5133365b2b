# Gold for k03-hamburg-40.json (webstyle10, writer k: a central-kitchen standard work sheet; written and annotated
# blind from the spec; CC0-1.0). JSON-LD, HowToSteps with a short `name` (a title, not a sentence) and `text`.
id: k03-hamburg-40
recipe: k03-hamburg-40.json
steps:
  - n: 1
    tasks:
      - [cut, "F:玉ねぎ"]             # the bracketed alternative gives no codes (rule 1)
  - n: 2
    tasks:
      - [heat, "E:フライパン", "A:油|サラダ油"]   # 油を熱する; 半量: a quantity
      - [stir_fry, "F:玉ねぎ"]        # あめ色になるまで: a state
      - [transfer, "U:バット"]        # ? 広げる (things spread out on a tray): the listed transfer
      - [rest, "E:冷蔵庫", "S:10℃以下|10℃"]   # ? a target temperature coded S
  - n: 3
    tasks:
      - [marinate, "F:パン粉", "F:牛乳"]   # 浸す; 牛乳に: a destination (rule 5)
  - n: 4
    tasks:
      - [add, "U:ミキサーボウル|ボウル", "F:ひき肉|合いびき肉", "A:塩"]   # ? ミキサーボウル typed U
      - [knead, "S:2分"]              # 練る; ? 低速 (a mixer speed) read as power, not S (rule 7)
      - [rest, "U:ボウル"]            # ? 冷やしておくこと: a rule worded as an instruction, kept; 事前に: not S; the bracket gives no codes
  - n: 5
    tasks:
      - [add, "F:@2|玉ねぎ", "F:@3|パン粉", "F:卵", "A:こしょう", "A:ナツメグ"]   # rule 10
      - [mix, "S:1分"]
  - n: 6
    tasks:
      - [shape]                       # 成形する; 計量する has no row
    dropped: [comment]                # a tip (〜と作業しやすい)
  - n: 7
    tasks:
      - [transfer, "U:天板", "U:クッキングシート"]   # 敷く (a sheet that lines: U)
      - [spread, "A:油|サラダ油"]     # 塗る; 薄く: not S
      - [transfer]                    # 並べる
  - n: 8
    tasks:
      - [heat, "E:スチコン", "C:preheat", "S:200℃"]   # ? 予熱する read like 弱火にする (webstyle9 NOTES 18); コンビモード: a mode, no code
      - [bake, "S:12分"]
  - n: 9
    dropped: [no-cooking, conditional]   # ? a core-temperature check; 未達の場合は…追加加熱: an action that hangs on the check
  - n: 10
    tasks:
      - [transfer, "U:ホテルパン"]    # ? ホテルパン (a gastronorm pan) typed U
      # 保温庫で保管する: 保管する has no row; the bracket gives no codes
