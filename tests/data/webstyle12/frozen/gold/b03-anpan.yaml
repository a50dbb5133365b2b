# Gold for b03-anpan.html (webstyle12, writer b: a bread and 和菓子 class handout; written and annotated blind from the
# spec; CC0-1.0). HTML with two JSON-LD scripts (an Organization, then the Recipe); HowToSteps with `name` (a title,
# not annotated), `text` and `image`; the body not annotated.
id: b03-anpan
recipe: b03-anpan.html
steps:
  - n: 1
    tasks:
      - [knead]                       # ? a pointer to another handout inside a sentence with an action: the action kept (section 2); the bracket gives no codes
  - n: 2
    tasks:
      - [shape]                       # 丸める
      - [add, "U:ボウル"]
      - [cover, "U:ラップ"]
      - [rest, "S:30℃", "S:40分"]     # ? 一次発酵させる (b01 5)
  - n: 3
    tasks:
      - [cut, "F:あん|こしあん"]      # ? 6等分にする read as cutting (b01 7); the bracket gives no codes
      - [shape]                       # 丸めておく
    dropped: [conditional]            # ※ 〜場合は
  - n: 4
    tasks:
      - [cut]                         # ? 6等分する; ガスを抜く has no row
      - [shape]                       # 丸め直す
      - [cover, "U:濡れ布巾"]         # ? 布巾をかける (b01 7)
      - [rest, "S:15分"]              # ? ベンチタイムをとる read as resting (rule 15)
  - n: 5
    tasks:
      - [transfer, "F:生地"]          # ? 押し広げる: 押す has no row, the compound read by 広げる (webstyle11 すり合わせる); 手のひらで: a body part; 直径10cm: a size
      - [transfer, "F:あん|こしあん"] # のせる
      - [wrap]                        # 包む
  - n: 6
    tasks:
      - [transfer, "U:クッキングシート", "U:天板"]   # クッキングシートを敷いた天板: a relative clause (rule 12); つまむ, 閉じる have no row
      - [transfer, "U:天板"]          # 並べる
  - n: 7
    tasks:
      - [rest, "T:めん棒", "S:35℃", "S:30分"]   # ? 押す, くぼみを作る have no row: the tool attaches to the next task (rule 5); 二次発酵させる
  - n: 8
    tasks:
      - [heat, "E:オーブン", "C:preheat", "S:190℃"]
  - n: 9
    tasks:
      - [spread, "F:溶き卵|溶き卵（つや出し用）", "T:刷毛"]
      - [transfer, "F:桜の塩漬け"]    # のせる; くぼみに: no code
  - n: 10
    tasks:
      - [bake, "S:190℃", "S:12分"]
      - [transfer, "U:網"]
      - [rest]                        # 冷ます
  - n: 11
    tasks:
      - [marinate, "F:桜の塩漬け", "A:水", "S:5分"]   # ? a ※ note giving a needed preparation, not advice (rule 8): kept; 浸ける; 塩抜きする has no row
      - [wipe, "T:キッチンペーパー"]  # 水気 not coded (rule 6); 使う has no row
