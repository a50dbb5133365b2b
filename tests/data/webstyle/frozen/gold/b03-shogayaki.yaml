# Gold for b03-shogayaki.txt (written for this project, CC0-1.0). One step a line, circled numbers.
id: b03-shogayaki
recipe: b03-shogayaki.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:キャベツ"]
      - [marinate, "A:冷水", "S:5分"]  # cold water is water (A); not in the ingredient list
      - [drain, "S:しっかり"]
      - [cut, "F:玉ねぎ"]
    dropped: [not-procedure]
  - n: 2
    tasks:
      - [add, "U:ボウル", "F:おろししょうが", "A:しょうゆ", "A:酒", "A:みりん", "A:砂糖"]  # たれ group (dash header ―たれ―) expands
      - [mix]
    dropped: [not-procedure, comment]  # heading fused with no separator; the sugar tip explains (〜と早く溶けます)
  - n: 3
    tasks:
      - [cut, "F:豚肉|豚ロース薄切り肉", "T:包丁"]  # ? noun+する 筋切りする taken as cut
    dropped: [not-procedure, comment]
  - n: 4
    tasks:
      - [sprinkle, "F:豚肉|豚ロース薄切り肉", "T:茶こし", "F:小麦粉", "S:薄く"]  # ? tea strainer typed T (a hand tool here); 薄く is the degree of dusting (as うすく in puripuri-6), not a cut size
      # はたいて落とす: as in puripuri-1, 落とす only in its drop-into sense; no task
    dropped: [not-procedure, comment]  # 〜のがポイントです
  - n: 5
    tasks:
      - [add, "E:フライパン", "A:サラダ油"]
      - [heat, "C:medium"]
      - [transfer, "F:豚肉|豚ロース薄切り肉", "T:トング"]
      - [bake]  # 焼き色がついたら follows a transfer, not a bake: a task again (rule 13)
      - [flip]
      - [add, "F:玉ねぎ", "F:肉|豚ロース薄切り肉"]  # the meat named as destination (肉のすき間に) is an F code (rule 5)
      - [bake, "S:1分半"]
    dropped: [not-procedure, conditional, conditional]  # ? 〜場合は alternative runs over two sentences; the second (その際は…) belongs to it
  - n: 6
    tasks:
      - [wipe, "E:フライパン", "T:キッチンペーパー"]  # what is wiped off (脂) is not coded (rule 6); paper used to wipe is T
      - [pour, "F:@2|たれ"]  # ? a food named with a reference is ONE code (rule 10), so the たれ group is not expanded here
      - [heat, "C:high"]
      - [mix, "E:フライパン"]  # ゆする is not in the table: its E word attaches to the next task
      - [heat_off]  # 照りが出たら is a state clause
    dropped: [not-procedure, comment]  # 〜ましょう advice
  - n: 7
    tasks:
      - [transfer, "U:器", "F:@1|キャベツ"]
      - [transfer, "F:@6"]  # ? 汁ごと (with its juices) read as manner, not a food code
    dropped: [not-procedure, conditional]  # 〜ていたら: depends on what is left in the pan
