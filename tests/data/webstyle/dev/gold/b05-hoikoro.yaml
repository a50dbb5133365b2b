# Gold for b05-hoikoro.txt (written for this project, CC0-1.0). One step a line, number + full-width space.
id: b05-hoikoro
recipe: b05-hoikoro.txt
steps:
  - n: 1
    tasks:
      - [boil, "E:鍋", "A:湯"]  # たっぷり is a quantity, not S; 湯 is water (A), not in the list
      - [add, "A:酒", "F:長ねぎの青い部分", "F:豚肉|豚肩ロースかたまり肉"]  # group A expands in list order, then the pork
      - [parboil, "C:low", "S:20分"]
      - [heat_off]
      - [rest]  # ? 冷めるまで置く read as one rest (the まで clause restates the rest, as 焼き色が付くまで焼く is one bake); そのまま is not a manner adverb
  - n: 2
    tasks:
      - [transfer, "F:@1|豚肉|豚肩ロースかたまり肉"]  # 【1】の豚肉: one code with the reference (rule 10)
      - [wipe]  # 水気 not coded (rule 6)
      - [cut]  # 5mm厚さ is a cut size, not S
    dropped: [comment]
  - n: 3
    tasks:
      - [cut, "F:キャベツ"]  # compound 切り取る: first verb's operation (rule 4); 芯 is what is removed
      - [cut]  # ざく切りに with the verb elided (parallel construction)
      - [trim, "F:ピーマン"]
      - [cut]
      - [cut, "F:長ねぎ"]
      - [cut, "F:にんにく"]
      - [mix, "A:甜麺醤", "A:しょうゆ", "A:酒", "A:砂糖", "A:豆板醤"]  # header 【B（※先に混ぜる）】 names group B
  - n: 4
    tasks:
      - [heat, "E:フライパン", "A:サラダ油", "C:medium"]
      - [transfer, "F:@2|豚肉|豚肩ロースかたまり肉"]
      - [bake, "S:こんがり"]
      - [add, "F:にんにく"]  # 脂が出てきたら is a state clause
      - [stir_fry]
      - [transfer, "F:豚肉|豚肩ロースかたまり肉"]
    dropped: [comment]  # chef's explanation 〜ことで…生まれます
  - n: 5
    tasks:
      - [add, "E:フライパン", "F:@4", "F:キャベツ", "F:ピーマン", "F:長ねぎ"]
      - [stir_fry, "C:high"]
      - [sprinkle, "A:塩"]
      - [add, "F:豚肉|豚肩ロースかたまり肉"]  # 少し sits inside the state clause: not coded (rule 11)
      - [add, "A:甜麺醤", "A:しょうゆ", "A:酒", "A:砂糖", "A:豆板醤"]
      - [stir_fry, "S:手早く"]
      - [transfer, "U:器"]
