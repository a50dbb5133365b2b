# Gold for c07-sansai-tempura.txt (webstyle8, writer c: an outdoor/camp cook's blog; written and annotated blind from
# the spec; CC0-1.0). Steps are blocks numbered 「1.」, each line ends a sentence; deep-frying in a skillet over a
# campfire (焚き火 typed E), a temperature check with chopsticks.
id: c07-sansai-tempura
recipe: c07-sansai-tempura.txt
steps:
  - n: 1
    tasks:
      - [trim, "F:タラの芽"]          # ? はかまを取る: a part removed, as ヘタ・芯 (trim)
      - [cut]                         # 切り込みを入れる; 根元, 十字の: no code
      - [peel, "F:ふきのとう"]        # 葉をむく; 1枚: a quantity
      - [wash, "F:こごみ", "S:軽く"]
      - [wipe, "S:しっかり"]          # 水気: removed, not coded
  - n: 2
    tasks:
      - [add, "U:ボウル|ボール", "A:冷水|水", "F:卵"]
      - [mix]                         # 溶きほぐす
      - [add, "F:薄力粉"]             # ? ふるい入れる: ふるう (sift) has no row, so 入れる decides (rule 4)
      - [mix, "T:菜箸", "S:ざっくり"] # 粉が少し残るくらいに: a state; 衣の完成: no code
    dropped: [comment]                # 混ぜすぎると…: hypothetical
  - n: 3
    tasks:
      - [add, "E:スキレット", "A:揚げ油|油"]   # 2cmくらい: a quantity
      - [heat, "E:焚き火"]            # ? 焚き火 typed E (a heater); 熱する
    dropped: [no-cooking]             # ? the chopstick temperature check, though it names 入れる (webstyle7 NOTES 6)
  - n: 4
    tasks:
      - [sprinkle, "F:山菜", "F:薄力粉", "S:薄く"]   # まぶす; 山菜に: a food as destination; 薄く on a coat is S (webstyle7 NOTES 16)
      - [marinate, "F:衣"]            # くぐらせる; 衣に: a food as destination
      - [deep_fry, "S:1〜2分", "S:カラッと"]   # ? カラッと as a manner adverb (as こんがり)
    dropped: [comment]                # 〜と形がきれい: advice
  - n: 5
    tasks:
      # 揚がったら restates the deep_fry just instructed (rule 13)
      - [transfer, "T:トング"]        # 取り出す
      - [transfer, "U:網"]            # のせる; 網 a rack, U
      - [drain]                       # 油を切る
      - [sprinkle, "A:塩", "S:パラッと"]   # ? パラッと as a manner adverb; 熱いうちに: a state; 食え: no task
  - n: 6
    excluded: comment                 # ? a disposal note (as storage notes, webstyle7 NOTES 4), although it names 冷ます; then a warning
