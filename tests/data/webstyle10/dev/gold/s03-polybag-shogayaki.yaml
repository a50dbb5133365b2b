# Gold for s03-polybag-shogayaki.txt (webstyle10, writer s: a ズボラ single-portion post; written and annotated blind
# from the spec; CC0-1.0). Group 【A】 named by its mark; the marinade is called たれ later (no group of that name).
id: s03-polybag-shogayaki
recipe: s03-polybag-shogayaki.txt
steps:
  - n: 1
    tasks:
      - [add, "U:ポリ袋", "A:しょうゆ", "A:みりん", "A:酒", "A:砂糖", "A:チューブしょうが|しょうが"]   # A; ? tube ginger typed A
      - [knead]                       # ? 揉む over the bag, then 混ぜる: two listed verbs, two tasks; 袋の上から: no code
      - [mix]
  - n: 2
    tasks:
      - [add, "F:豚こま|豚こま切れ肉"]
      - [knead, "S:よく"]             # 揉み込む; 空気を抜く, 口をしばる have no row
      - [rest, "S:10分"]              # ? 放置 (a verbless noun, 置く for a time) as rest (rule 15)
    dropped: [conditional]            # 〜人は5分でも大丈夫: an alternative
  - n: 3
    tasks:
      - [cut, "F:玉ねぎ"]             # 薄切りに (the verb elided); ? ほぐせるくらい: a degree clause in the potential, no task
    dropped: [comment]
  - n: 4
    tasks:
      - [add, "F:片栗粉", "U:袋|ポリ袋"]
      # ? 袋を振る (shaking the bag) is not the listed sprinkle sense: no task (rule 15); もう一回, シャカシャカ not coded
  - n: 5
    tasks:
      - [add, "E:フライパン", "A:油|サラダ油"]   # 油をひく
      - [heat, "C:medium"]
      - [stir_fry, "F:玉ねぎ"]
  - n: 6
    tasks:
      - [add, "U:袋|ポリ袋", "F:豚肉|豚こま切れ肉", "F:たれ"]   # ? 袋の豚肉: the bag coded as the source; たれごと: the marinade with it
  - n: 7
    tasks:
      - [mix, "F:肉|豚こま切れ肉"]    # ほぐしながら (rule 2)
      - [stir_fry]                    # とろみがつくまで: a state
    dropped: [conditional]            # 焦げそうなら火を弱めてね
  - n: 8
    tasks:
      - [transfer, "F:ご飯"]          # のせる; ご飯の上に: a food as destination (rule 5)
    dropped: [comment]                # 〜と…っぽくなる: advice
