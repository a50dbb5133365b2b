# Gold for n03-shumai.txt (webstyle13, writer n: email newsletters and voice-assistant readouts; written and annotated
# blind from the spec; CC0-1.0). Recipe data, steps `1)`, group mark ＊; two unnumbered footer lines are steps 9-10.
id: n03-shumai
recipe: n03-shumai.txt
steps:
  - n: 1
    tasks:
      - [trim, "F:干し椎茸"]          # ? 軸を取る; 水で戻す: rehydrating, no task (webstyle12 NOTES 13), its 水 (an A code) not carried (rule 5)
      - [cut]                         # みじん切りにする
      - [cut, "F:玉ねぎ"]
  - n: 2
    tasks:
      - [add, "U:ボウル", "F:ひき肉|豚ひき肉", "A:醤油", "A:砂糖", "A:ごま油", "A:オイスターソース", "A:塩"]   # ＊ members
      - [knead]                       # 練る; 粘りが出るまで: a state
      - [add, "F:@1", "F:片栗粉"]
      - [mix]                         # さらに: not S
  - n: 3
    tasks:
      - [transfer, "F:しゅうまいの皮", "F:@2"]   # のせる; 皮に: a destination food; 大さじ1ずつ: a quantity
      - [wrap]                        # 包む; 輪を作る has no row
      - [transfer, "F:グリーンピース|グリーンピース（冷凍）"]   # 上に: no code
  - n: 4
    tasks:
      - [cut, "F:キャベツ"]           # ちぎって
      - [transfer, "E:フライパン"]    # ? 敷く (things); フライパンに coded on the 敷く it governs, キャベツ on the first clause
      - [transfer, "F:@3"]            # 並べる
  - n: 5
    tasks:
      - [pour, "A:水", "E:フライパン"]   # 縁から: no code
      - [cover]
      - [heat, "C:medium"]
  - n: 6
    tasks:
      - [boil]                        # 沸騰したら: another operation (heat) in between (rule 13)
      - [heat, "C:medium"]            # 弱めの中火にする
      - [steam, "S:8分"]
  - n: 7
    tasks:
      - [heat_off]
      - [rest, "S:2分"]               # ? 蒸らす; 蓋をしたまま: a state, no cover task (NOTES 17)
  - n: 8
    tasks:
      - [transfer, "U:器"]
      - [serve, "A:酢醤油", "A:からし"]   # ? an optional clause kept (rule 8); 酢醤油 and からし typed A (seasonings)
  - n: 9
    excluded: comment                 # a sale (PR line)
  - n: 10
    excluded: comment                 # an unsubscribe footer
