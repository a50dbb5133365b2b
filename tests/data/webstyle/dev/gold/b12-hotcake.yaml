# Gold for b12-hotcake.txt (written for this project, CC0-1.0). One step a line, circled numbers; groups A/B by leading letter.
id: b12-hotcake
recipe: b12-hotcake.txt
steps:
  - n: 1
    tasks:
      - [add, "U:ボウル", "F:卵", "F:牛乳", "F:プレーンヨーグルト"]  # group B expands
      - [mix, "T:泡立て器", "S:よく"]
  - n: 2
    tasks:
      - [add, "F:ホットケーキミックス", "A:砂糖"]  # group A expands
      - [mix, "T:ゴムベラ", "S:さっくり"]  # さっくりと: manner adverb (S); the 程度に clause is a state
    dropped: [comment]
  - n: 3
    tasks:
      - [heat, "E:フライパン", "C:medium"]
      - [add, "A:サラダ油", "S:薄く"]  # 油をひく is add; 薄く as うすく in puripuri-6
      - [wipe, "T:キッチンペーパー"]  # 余分な油 is what is wiped off: not coded (rule 6)
      - [transfer, "T:ぬれぶきん", "E:フライパン"]  # ? 置く with a place only is transfer (rule 11); the wet cloth holds the pan, so T; 一度 is a sequence word
  - n: 4
    tasks:
      - [heat, "C:low"]
      - [pour, "T:お玉", "F:生地", "S:一気に"]  # ? お玉1杯分 is a quantity phrase but names the ladle used: T coded
      - [cover]
      - [bake, "S:3〜4分"]
      - [flip, "T:フライ返し"]  # 泡が出てきたら is a state clause
  - n: 5
    tasks:
      - [cover]
      - [bake, "S:2分"]
    dropped: [not-procedure, conditional]  # the skewer doneness test ending in 焼き上がり (as puripuri-6 step 4); 〜てきたら depends on the test
  - n: 6
    tasks:
      - [transfer, "U:器"]
      - [transfer, "A:バター"]  # のせる
      - [pour, "A:メープルシロップ"]  # syrup is A
    dropped: [conditional, conditional]  # ? 〜場合は alternative over two sentences; the second continues it
