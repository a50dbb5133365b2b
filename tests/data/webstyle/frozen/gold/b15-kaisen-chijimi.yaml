# Gold for b15-kaisen-chijimi.txt (written for this project, CC0-1.0). One step a line, (n) numbers, headings fused by a half-width space.
id: b15-kaisen-chijimi
recipe: b15-kaisen-chijimi.txt
steps:
  - n: 1
    tasks:
      - [marinate, "F:シーフードミックス|冷凍シーフードミックス", "A:塩水"]  # ? つける read as 浸ける (soak): marinate; 解凍する is not in the table
      - [wipe, "T:キッチンペーパー"]
      - [cut, "F:にら"]
      - [cut, "F:玉ねぎ"]  # parallel construction, verb elided
      - [cut, "F:にんじん"]
      - [mix, "A:しょうゆ", "A:酢", "A:砂糖", "F:白いりごま"]  # ＜たれ＞ group expands; sesame is F
    dropped: [not-procedure]
  - n: 2
    tasks:
      - [add, "U:ボウル", "F:薄力粉", "F:片栗粉", "F:卵", "A:水", "A:鶏ガラスープの素"]  # ＜生地＞ group expands
      - [mix, "T:泡立て器"]  # なめらかになるまで is a state clause
      - [add, "F:@1|野菜", "F:@1|シーフードミックス|冷凍シーフードミックス"]  # a reference introducing a list applies to each food of it (rule 10)
      - [mix, "S:さっくり"]
    dropped: [not-procedure]
  - n: 3
    tasks:
      - [heat, "E:フライパン", "A:ごま油", "C:medium"]
      - [pour, "F:@2"]
      - [transfer, "T:ヘラ"]  # 広げる is a listed transfer; 丸く is a shape
      - [bake, "T:ヘラ", "S:4分"]  # 押さえる is not in the table: its T word attaches to the bake
      - [flip]  # 焼き色がついたら restates the bake just instructed (rule 2a)
    dropped: [not-procedure]  # heading カリッと焼く: its adverb is not coded
  - n: 4
    tasks:
      - [pour, "A:ごま油", "E:フライパン"]
      - [bake, "T:ヘラ", "S:ぎゅっと", "S:3分"]  # 押しつける is not in the table: its T and S words attach to the bake (rule 5)
      - [flip]  # もう一度 is a sequence word
      - [bake, "S:1分"]
      - [transfer]
      - [cut, "T:キッチンばさみ"]
      - [transfer, "U:器"]
      - [serve, "A:しょうゆ", "A:酢", "A:砂糖", "F:白いりごま"]  # ? the named group たれ expands, as the brief's rule for named groups says, though it was mixed in step 1
    dropped: [not-procedure, comment, conditional]  # heading; 〜ほど…仕上がります; 〜ようなら
