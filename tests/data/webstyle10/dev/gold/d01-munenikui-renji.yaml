# Gold for d01-munenikui-renji.html (webstyle10, writer d: a diet / fitness blog; written and annotated blind from the
# spec; CC0-1.0). HTML with JSON-LD; HowToSteps with `text` only; group A as a leading letter (`A ポン酢 30g`);
# the nutrition block, the description and the HTML body are not annotated.
id: d01-munenikui-renji
recipe: d01-munenikui-renji.html
steps:
  - n: 1
    tasks:
      - [trim, "F:鶏むね肉"]          # ? 皮を取り除く: 取り除く is trim; 皮を剥く would be peel
    dropped: [comment]                # ? フォークで…刺しておくと、…縮みにくい: a hypothetical 〜と; 刺す has no row
  - n: 2
    tasks:
      - [cut, "T:包丁"]               # ? 包丁を入れる (listed cut): the tool named in the phrase coded T; 観音開きにする restates it; 均一にする has no row
  - n: 3
    tasks:
      - [transfer, "U:耐熱皿"]        # のせる
      - [sprinkle, "A:塩", "A:ラカント"]   # まぶす; ラカント (a sweetener) typed A like 砂糖
      - [rest, "S:10分"]              # 置く with a duration
    dropped: [comment]
  - n: 4
    tasks:
      - [sprinkle, "A:酒"]            # ふりかける
      - [cover, "U:ラップ", "S:ふんわり"]   # ? ふんわり as an adverb of manner (S)
      - [microwave, "E:電子レンジ", "S:3分"]   # レンジで加熱する; the bracketed 600W gives no codes
  - n: 5
    tasks:
      - [flip]
      - [microwave, "E:レンジ|電子レンジ", "S:2分"]   # さらに: not S
    dropped: [conditional]            # 〜が残っていたら…追加してください
  - n: 6
    tasks:
      - [rest, "S:10分"]              # 蒸らす; そのまま: no code
    dropped: [comment, comment]       # a tip; 〜と…パサつきません (hypothetical)
  - n: 7
    tasks:
      - [cut, "F:長ねぎ"]             # みじん切り, the verb elided (rule 4)
      - [grate, "F:しょうが"]         # すりおろす
      - [mix, "A:ポン酢", "A:ごま油"] # Aと: the group
  - n: 8
    tasks:
      - [cut, "F:鶏肉|鶏むね肉"]      # 食べやすく: not S
      - [transfer, "U:お皿|皿"]       # 盛る
      - [pour, "F:@7|たれ"]           # かける; 完成 in the same sentence gives no code
  - n: 9
    excluded: comment                 # ? a nutrition line (PFC / kcal): information, not an instruction
  - n: 10
    excluded: conditional             # 作り置きするなら…: an optional storage
