# Gold for e06-shiratama.txt (webstyle9, writer e: a school 家庭科 調理実習 handout; written and annotated blind from
# the spec; CC0-1.0). Step numbers `1　` (a full-width space); a clean-up step at the end.
id: e06-shiratama
recipe: e06-shiratama.txt
steps:
  - n: 1
    tasks:
      - [add, "U:ボウル", "F:白玉粉"]
      - [add, "A:水", "S:少しずつ"]
      - [knead]                       # 手でこねる; 手: no code
  - n: 2
    tasks:
      # 耳たぶくらいのかたさになったら: a state; ? 16等分する: no row, as e04
      - [shape]                       # 丸める
    # ? へこませる has no row (in the same sentence as 丸める, so the sentence is kept)
  - n: 3
    tasks:
      - [boil, "E:鍋", "A:湯"]        # 沸かす; たっぷりの: a quantity
      - [add, "F:白玉"]
  - n: 4
    tasks:
      # 浮き上がってきてから: a state
      - [parboil, "S:2分"]            # さらに: not S
  - n: 5
    tasks:
      # ? すくう has no row: 網じゃくし (typed T) attaches to the next task, the relative clause's add (rule 5, webstyle8 NOTES 14)
      - [add, "T:網じゃくし", "A:氷水|水", "U:ボウル"]   # 氷水を入れたボウル: a relative clause (rule 12)
      - [transfer, "U:ボウル"]        # 取る into something
      - [rest]                        # 冷やす
  - n: 6
    tasks:
      - [peel, "F:キウイ|キウイフルーツ"]
      - [cut]                         # いちょう切り
  - n: 7
    tasks:
      - [drain, "F:白玉"]             # 水気を切った白玉: a relative clause (rule 12)
      - [add, "U:器", "F:白玉", "F:みかん|みかん缶", "F:キウイ|キウイフルーツ"]
      - [rest, "F:サイダー"]          # ? 冷やしたサイダー: a relative clause; 冷やす done beforehand, coded as written
      - [pour, "F:サイダー", "S:静かに"]   # ? サイダー (a drink) typed F; 静かに: a manner adverb
  - n: 8
    excluded: comment                 # ? a clean-up step (洗う, ふく, 戻す of the tools after the meal), as a storage / care note (webstyle8 NOTES 4)
