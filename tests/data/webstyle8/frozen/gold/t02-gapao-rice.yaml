# Gold for t02-gapao-rice.json (webstyle8, writer t: a translated foreign-cuisine site; written and annotated blind
# from the spec; CC0-1.0). JSON-LD, HowToStep list with `position` and `text`; `A ` letters in ingredient strings.
id: t02-gapao-rice
recipe: t02-gapao-rice.json
steps:
  - n: 1
    tasks:
      - [cut, "F:ニンニク", "A:赤唐辛子"]   # chilli is A
    dropped: [conditional]            # 苦手なら取り除いて: an option on a judgement (rule 8)
  - n: 2
    tasks:
      - [cut, "F:パプリカ|パプリカ（赤）", "F:タマネギ"]   # 1cm角: a size
  - n: 3
    tasks:
      - [mix, "U:ボウル|ボール", "A:ナンプラー", "A:オイスターソース", "A:砂糖", "A:水"]   # 合わせる; group A
  - n: 4
    tasks:
      - [add, "E:フライパン", "A:サラダ油|油"]   # 全部: a quantity
      - [heat, "C:high"]
      - [crack, "F:卵"]               # 割り入れる (rule 4)
      # 白身のふちがカリカリになるまで: a state
      - [pour, "A:油|サラダ油", "T:スプーン"]   # かけながら
      - [bake]                        # 揚げ焼きにする
      - [transfer]                    # 取り出す
      - [drain]                       # 油を切る
    dropped: [not-procedure]          # 目玉焼きを作ります。: a heading sentence (rule 9; 作る has no row)
  - n: 5
    tasks:
      # 残す has no row; its E word フライパン attaches to the next task (rule 5); 同じ: no code
      - [stir_fry, "E:フライパン", "F:ニンニク", "A:赤唐辛子", "C:low"]
      # 香りが出たら: a state clause
      - [add, "F:鶏ひき肉"]
      - [mix]                         # ほぐしながら
      - [stir_fry, "C:medium"]
  - n: 6
    tasks:
      - [add, "F:パプリカ|パプリカ（赤）", "F:タマネギ"]
      - [stir_fry, "S:1分"]
  - n: 7
    tasks:
      - [pour, "E:フライパン", "F:@3"]   # 回し入れる
      - [stir_fry]                    # ? 絡めるように: a simile (as 切るように), no mix task
      - [heat_off]
      - [cut, "F:バジルの葉|バジル"]  # ちぎる; fresh herbs are F
      - [add]
      - [mix, "S:さっと"]
  - n: 8
    tasks:
      - [transfer, "U:皿|お皿", "F:ご飯"]   # 盛る
      - [transfer, "F:@7", "F:目玉焼き"]    # のせる
    dropped: [comment]                # ? よく混ぜて召し上がって: the eater's action (as 食べる時に…), comment
