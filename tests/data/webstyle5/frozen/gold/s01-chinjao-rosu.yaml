# Gold for s01-chinjao-rosu.txt (webstyle5, writer s: seasoning maker; written and annotated blind from the spec;
# CC0-1.0). Each line is a step (no blank lines); ＜…＞ sub-headings are fused to the step text with nothing between.
id: s01-chinjao-rosu
recipe: s01-chinjao-rosu.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:牛肉|牛もも薄切り肉"]
      - [knead, "A:酒", "A:しょうゆ", "A:こしょう", "F:片栗粉"]   # group 【下味】 by its mark; もみ込む: first verb
      - [cut, "F:ピーマン"]
      - [trim]                     # 種を除く
      - [cut]
      - [cut, "F:たけのこ|たけのこ（水煮）"]   # canned/boiled bamboo shoot coded by its written name (NOTES 15)
    dropped: [not-procedure]       # the fused heading ＜下ごしらえ＞ is its own sentence (rule 9)
  - n: 2
    tasks:
      - [cut, "F:長ねぎ", "F:しょうが"]
      - [mix, "A:マルミ特選オイスターソース|特選オイスターソース|オイスターソース", "A:マルミしょうゆ|しょうゆ", "A:酒", "A:砂糖"]   # 合わせる is mix; product names carry the generic form (NOTES 15)
  - n: 3
    tasks:
      - [heat, "E:フライパン", "A:サラダ油"]   # 大さじ1 is a quantity
      - [mix, "F:@1|牛肉"]         # ほぐしながら (rule 2); a food named with a reference is one code (rule 10)
      - [stir_fry, "C:medium"]
      # colour-change clause: state
      - [transfer]                 # 取り出す
    dropped: [not-procedure]       # heading ＜炒める＞
  - n: 4
    tasks:
      - [add, "A:サラダ油"]        # 足す; 残り is a quantity
      - [stir_fry, "F:ピーマン", "F:たけのこ|たけのこ（水煮）", "C:high", "S:1分"]
  - n: 5
    tasks:
      - [add, "F:@3|牛肉"]         # 戻し入れる is add
      - [add, "F:長ねぎ", "F:しょうが"]
      - [pour, "A:マルミ特選オイスターソース|特選オイスターソース|オイスターソース", "A:マルミしょうゆ|しょうゆ", "A:酒", "A:砂糖"]   # group 【A】
      - [stir_fry, "S:手早く"]
      - [sprinkle, "A:ごま油"]     # ふる is sprinkle (section 3); 仕上げに is no code
  - n: 6
    tasks:
      - [transfer, "U:器"]
