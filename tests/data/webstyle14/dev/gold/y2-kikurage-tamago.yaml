# Gold for y2-kikurage-tamago.txt (webstyle14, writer y: a 薬膳 blogger; written and annotated blind from the spec;
# CC0-1.0). Recipe data, `1.`; group ＜合わせ調味料＞ ended by a blank line.
id: y2-kikurage-tamago
recipe: y2-kikurage-tamago.txt
steps:
  - n: 1
    tasks:
      - [marinate, "F:きくらげ|乾燥黒きくらげ", "A:ぬるま湯", "S:20分"]   # ? つける in kana, the soaking 漬ける; 戻す (rehydrate): no row
      - [trim]                        # 石づきを取って
      - [cut]                         # ひと口大: a size
    dropped: [not-procedure]          # ? the step title 「きくらげを戻す」 fused to the sentence by nothing (rule 9)
  - n: 2
    tasks:
      - [cut, "F:トマト"]             # くし形: a shape
      - [cut, "F:にんにく"]
  - n: 3
    tasks:
      - [add, "F:卵", "A:塩"]         # ? the topic 卵 on the chain's first task; ひとつまみ（分量外）: a quantity and an aside
      - [mix]                         # 溶きほぐす
  - n: 4
    tasks:
      - [heat, "E:フライパン", "A:ごま油", "C:high"]
      - [pour, "F:卵液"]              # 流し入れる
      - [mix, "S:大きく"]             # ? 大きく of a stir (webstyle13 NOTES 24)
      - [transfer]                    # 取り出す; 半熟のうちに: a state
    dropped: [not-procedure]          # ? the step title 「卵を炒める」 fused by nothing (rule 9)
  - n: 5
    tasks:
      - [add, "A:ごま油", "F:にんにく"]   # 残りの: not a code
      - [heat, "C:low"]               # 弱火にかける
      - [add, "F:きくらげ|乾燥黒きくらげ", "F:トマト"]   # 香りが立ったら: a state (rule 2b)
      - [stir_fry, "C:medium"]
  - n: 6
    tasks:
      - [add, "A:オイスターソース", "A:醤油", "A:砂糖", "A:水"]   # 合わせ調味料: the group's name stands for its members
      - [add, "F:卵"]                 # 戻し入れる (rule 4)
      - [stir_fry, "S:さっと"]        # 炒め合わせる
  - n: 7
    tasks:
      - [transfer, "U:器"]
      - [cut, "F:小ねぎ"]             # 小口切りにした (rule 12)
      - [sprinkle, "F:小ねぎ"]        # 散らす
    dropped: [comment]                # food-therapy note
  - n: 8
    excluded: conditional             # ? 冷え性の方は…と…なります: advice for some readers, an optional longer heating (rule 8); comment is the other candidate
