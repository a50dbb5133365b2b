# Gold for v02-tofu-hamburg-noegg.txt (webstyle10, writer v: an allergy-friendly recipe site; written and annotated
# blind from the spec; CC0-1.0). Group 【A】 named by its mark.
id: v02-tofu-hamburg-noegg
recipe: v02-tofu-hamburg-noegg.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:玉ねぎ"]
  - n: 2
    tasks:
      - [wrap, "F:豆腐|木綿豆腐", "T:ペーパータオル"]   # 包む; paper that blots typed T
      - [rest, "S:10分"]
      - [drain]                       # 水気を切る
  - n: 3
    tasks:
      - [add, "U:ボウル", "F:ひき肉|豚ひき肉", "F:豆腐|木綿豆腐", "F:玉ねぎ", "F:片栗粉", "A:塩", "A:こしょう"]
      - [mix, "S:よく"]               # 粘りが出るまで: a state
  - n: 4
    tasks:
      - [shape]                       # 丸める; 4等分する has no row
      - [shape, "S:軽く"]             # ? 形を整える; 軽く from たたく (no row) attaches to the next task (rule 2b); 空気を抜く no row; 平たく: not S
  - n: 5
    tasks:
      - [heat, "E:フライパン", "A:油|植物油"]   # 油を熱する
      - [transfer]                    # 並べる
      - [bake, "C:medium"]
  - n: 6
    tasks:
      - [flip]                        # 焼き色がついたら: a state
      - [cover]
      - [bake, "C:low", "S:5分"]      # 蒸し焼きにする
  - n: 7
    excluded: no-cooking              # a doneness check (押す, 確かめる have no row)
  - n: 8
    tasks:
      - [transfer, "F:ハンバーグ"]    # 取り出す
      - [wipe, "E:フライパン", "T:ペーパータオル"]   # 拭き取る; the oil removed not coded (rule 6)
  - n: 9
    tasks:
      - [add, "A:ケチャップ", "A:中濃ソース", "A:水"]   # A
      - [simmer, "S:軽く"]            # 煮詰める
      - [add, "F:ハンバーグ"]         # 戻し入れる
      - [mix]                         # からめる
  - n: 10
    dropped: [comment, conditional]   # ? ※ an allergen note; 〜場合は…選んでください (選ぶ has no row, webstyle9 NOTES 6: 〜場合は)
