# Gold for s03-niku-shumai.json (webstyle7, writer s: supermarket / food-brand / cooperative recipe cards; written and
# annotated blind from the spec; CC0-1.0). JSON-LD, HowToSteps with `text` only; the letter `A ` in ingredient
# strings; steamed (蒸し器).
id: s03-niku-shumai
recipe: s03-niku-shumai.json
steps:
  - n: 1
    tasks:
      - [transfer, "F:干ししいたけ|しいたけ", "A:水"]   # ? 水で戻す (rehydrate): the listed 戻す as written (webstyle6 NOTES 9b)
      - [trim]                      # 軸を取る
      - [cut]
  - n: 2
    tasks:
      - [cut, "F:玉ねぎ"]
      - [sprinkle, "F:片栗粉"]      # まぶす
  - n: 3
    tasks:
      - [add, "U:ボウル|ボール", "F:豚ひき肉", "A:しょうゆ", "A:砂糖", "A:ごま油", "F:おろししょうが"]   # group A
      - [knead, "S:よく"]           # 練る; 粘りが出るまで: a state; the hands are no tool
  - n: 4
    tasks:
      - [add, "F:しいたけ|干ししいたけ", "F:玉ねぎ"]
      - [mix]                       # さらに: sequence word
  - n: 5
    tasks:
      - [transfer, "F:しゅうまいの皮", "F:あん"]   # のせる; 皮の中央に: a food as destination (rule 5); あん: the filling, an intermediate
      - [wrap]                      # 包む; 輪を作った…押し込むようにして: a simile (作る has no row)
      - [transfer, "F:グリーンピース|グリーンピース（冷凍）"]   # 上に: a place; 1粒ずつ: quantity
  - n: 6
    tasks:
      - [transfer, "E:蒸し器", "F:キャベツの葉|キャベツ"]   # 敷く (things)
      - [transfer, "F:しゅうまい"]  # 並べる; 間隔をあけて: no code
  - n: 7
    tasks:
      - [steam, "E:蒸し器", "C:high", "S:10〜12分"]   # 蒸気の上がった: a state relative clause, no task
      - [cover]                     # ? ふたを開ける read as 蓋を取る (rule 15); the warning clause gives no code, the sentence is kept
  - n: 8
    tasks:
      - [transfer, "U:器"]
      - [serve, "A:からし", "A:しょうゆ"]   # an optional clause in a sentence with another action is kept (rule 8)
