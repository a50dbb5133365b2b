# Gold for b21-niku-udon.txt (written for this project, CC0-1.0). One step a line.
id: b21-niku-udon
recipe: b21-niku-udon.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:長ねぎ"]
      - [cut, "F:しいたけ|生しいたけ"]  # 切り落とす: first verb (rule 4); the removed 石づき is not coded
      - [cut, "F:軸|生しいたけ"]  # 切り離す: first verb; a food part named alone is coded like 白身|卵
      - [cut, "F:かさ|生しいたけ"]
      - [cut, "F:軸|生しいたけ"]  # 割く is a listed cut; 手で names no tool code; 細く is a cut shape
      - [cut, "F:豚肉|豚バラ薄切り肉"]
  - n: 2
    tasks:
      - [add, "E:小鍋", "A:水", "A:砂糖", "A:しょうゆ", "A:酒"]  # ? 小鍋 (a small pot) typed E like 鍋; group B expands
      - [boil, "C:medium"]  # 煮立てる
      - [add, "F:豚肉|豚バラ薄切り肉", "F:軸|生しいたけ"]
      - [mix, "T:菜箸"]  # ほぐす
      - [simmer]  # 煮詰める; 煮汁がなくなるまで is a state clause, its food not coded
  - n: 3
    tasks:
      - [add, "E:鍋", "A:だし汁", "A:薄口しょうゆ", "A:みりん", "A:塩"]  # group A expands
      - [heat]
      - [boil]
      - [add, "F:かさ|生しいたけ"]
      - [simmer, "C:low", "S:2分"]
    dropped: [reference]
  - n: 4
    tasks:
      - [parboil, "F:冷凍うどん", "A:湯", "S:1分"]  # たっぷり is a quantity
      - [drain, "U:ザル"]
  - n: 5
    tasks:
      - [add, "U:器", "F:うどん|冷凍うどん"]
      - [pour, "F:@3"]  # 熱々の is not a C code (only 熱した/温めた before cookware)
      - [transfer, "F:@2|豚肉|豚バラ薄切り肉"]  # ? the object is separated from のせる by 冷めないうちに, a negated clause: nothing cools, so no rest task
      - [transfer, "F:長ねぎ"]
      - [sprinkle, "A:七味唐辛子"]  # optional clause inside a sentence with another action: kept (rule 8); chilli is A
