id: 09-mabo-tofu
recipe: 09-mabo-tofu.txt
# Named groups: 合わせ調味料 and 水溶き片栗粉 stand for their members, in list order, wherever the steps name them.
steps:
  - n: 1
    tasks:
      - [cut, "F:豆腐|木綿豆腐"]
      # one verb with a list of three objects: one task (not the elided-verb parallel of rule 4)
      - [cut, "F:ねぎ|長ねぎ", "F:にんにく", "F:しょうが"]
  - n: 2
    tasks:
      - [mix, "A:水", "A:鶏ガラスープの素", "A:醤油", "A:砂糖", "A:オイスターソース"]
      - [mix, "F:片栗粉", "A:水"]
  - n: 3
    tasks:
      - [heat, "E:フライパン", "A:サラダ油"]
      - [stir_fry, "F:にんにく", "F:しょうが", "C:low"]
      - [add, "F:ひき肉|豚ひき肉"]          # 香りが立ったら is a state clause
      - [stir_fry, "C:medium"]
  - n: 4
    tasks:
      - [add, "A:豆板醤"]
      - [stir_fry, "S:さっと"]
      - [pour, "A:水", "A:鶏ガラスープの素", "A:醤油", "A:砂糖", "A:オイスターソース"]
  - n: 5
    tasks:
      - [boil]
      - [add, "F:豆腐"]
      - [simmer, "S:2分"]
  - n: 6
    tasks:
      - [heat_off]                          # 一度 and 再び are sequence words
      - [pour, "F:片栗粉", "A:水"]
      - [heat]                              # 火にかける
      - [mix]                               # とろみがつくまで is a state clause
  - n: 7
    tasks:
      - [add, "F:ねぎ|長ねぎ"]
      - [pour, "A:ごま油"]                  # 回しかける
