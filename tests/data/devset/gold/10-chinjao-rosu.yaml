id: 10-chinjao-rosu
recipe: 10-chinjao-rosu.txt
# Groups marked with a letter and white space (A 酒 …, B …).
steps:
  - n: 1
    tasks:
      - [cut, "F:豚肉|豚ロース薄切り肉"]
      - [knead, "A:酒", "A:醤油", "F:片栗粉"]    # もみ込む
      - [rest, "S:10分"]                         # 置く with a duration
  - n: 2
    tasks:
      - [cut, "F:ピーマン|ﾋﾟｰﾏﾝ"]
      - [trim]                                   # 種を取る; what is removed is not coded
      - [cut]
      - [cut, "F:たけのこ|たけのこ水煮"]
  - n: 3
    tasks:
      - [heat, "E:フライパン", "A:油|サラダ油"]
      - [mix, "F:@1"]                            # ほぐしながら (rule 2)
      - [stir_fry, "C:medium"]
  - n: 4
    tasks:
      - [add, "F:@2"]
      - [stir_fry, "C:high", "S:1分"]            # 炒め合わせる
  - n: 5
    tasks:
      - [pour, "A:オイスターソース", "A:醤油", "A:砂糖"]
      - [mix]                                    # 絡めたら: temporal clause with an operation verb
      - [transfer, "U:お皿|皿"]
    dropped: [comment]                           # the ※ note belongs to step 5
