# Gold for o01-teriyaki-skillet.txt (webstyle13, writer o: a Japanese blogger living abroad; written and annotated
# blind from the spec; CC0-1.0). Recipe data, steps `1.`, group 【A】; English words in the text.
id: o01-teriyaki-skillet
recipe: o01-teriyaki-skillet.txt
steps:
  - n: 1
    tasks:
      - [wipe, "T:キッチンペーパー", "F:鶏もも肉"]   # 水気: what a wipe removes (rule 6)
      - [trim]                        # ? 余分な脂を取り除く: the part removed is not coded (NOTES 14); the topic 鶏もも肉は codes on the first clause only (NOTES 13)
    dropped: [comment]
  - n: 2
    tasks:
      - [cut, "T:包丁"]               # 包丁を入れる; 開く has no row
      - [sprinkle, "A:Kosher salt"]   # 両面に: no code
      - [rest, "S:10分"]              # 置く with a duration (rule 11)
  - n: 3
    tasks:
      - [add, "U:ボウル|小さめのボウル", "A:醤油", "A:みりん", "A:砂糖", "A:酒|酒（なければ白ワイン）", "F:おろし生姜"]   # ? おろし生姜 F (grated fresh, webstyle12 NOTES 21)
      - [mix, "S:よく"]
  - n: 4
    tasks:
      - [sprinkle, "F:鶏肉|鶏もも肉", "F:片栗粉|片栗粉（cornstarchでも可）", "S:薄く"]   # ? 薄く of a coat as S (puripuri-6 3 うすく引く; NOTES 18); 鶏肉に: a destination food (rule 5)
    dropped: [comment]
  - n: 5
    tasks:
      - [add, "E:スキレット", "A:サラダ油"]   # 油をひく
      - [heat, "C:medium"]            # ? medium heat（中火）: the English heat word, its Japanese gloss in brackets gives no second code
      - [transfer, "F:鶏肉|鶏もも肉"] # 並べる; 面を下にして: no code
  - n: 6
    tasks:
      - [bake, "S:5分"]               # 焼き色がついたら: a state
      - [flip, "T:トング"]            # 裏返す
      - [cover]                       # 蓋をする
      - [bake, "C:low", "S:5分"]      # 蒸し焼きにする
  - n: 7
    tasks:
      - [cover]                       # 蓋を取る (section 3)
      - [wipe, "T:キッチンペーパー"]  # 脂 not coded (rule 6); 出てきた: 出る has no row
  - n: 8
    tasks:
      - [pour, "F:@3|たれ"]           # 3のたれ (rule 10); 回し入れる
      - [heat, "C:medium"]            # ? 中火に戻す: a heat change (〜火にする), not 戻す's transfer (NOTES 12)
      - [pour, "T:スプーン", "F:たれ"]   # たれをかけながら (rule 2, ながら)
      - [simmer]                      # 煮からめる; とろみがついたら: a state
      - [heat_off]
  - n: 9
    tasks:
      - [transfer, "U:まな板"]        # ? 取り出す; まな板 typed U (a place things go)
      - [cut]                         # 食べやすく: not S
      - [transfer, "U:皿"]            # 盛る
    dropped: [comment]                # 七味をかけるのが我が家流: a habit, not an instruction
