# Gold for b13-cheese-omelette.html (written for this project, CC0-1.0).
# An HTML page whose <script type="application/ld+json"> holds a schema.org Recipe; each HowToStep is one step.
id: b13-cheese-omelette
recipe: b13-cheese-omelette.html
steps:
  - n: 1
    tasks:
      - [crack, "U:ボウル", "F:卵"]  # compound 割りほぐす: first verb 割る (rule 4)
      - [add, "F:牛乳", "A:塩", "A:こしょう"]
      - [mix, "T:菜箸", "F:白身|卵"]  # ? 白身を切るように is the manner of the mix (切る in its egg-beating sense, as puripuri-5): one mix, coding the white like 白身|卵
    dropped: [not-procedure]
  - n: 2
    tasks:
      - [heat, "E:フライパン", "C:medium"]
      - [add, "A:バター"]
      - [dissolve]
      - [pour, "F:卵液"]  # バターが溶けて restates the dissolve just instructed (rule 13): no task; 泡が小さくなってきたら is a state clause; すぐに is a sequence word; 卵液 is the intermediate of step 1, not in the list
    dropped: [not-procedure]
  - n: 3
    tasks:
      - [mix, "T:菜箸", "S:手早く"]  # 大きく qualifies the verb 描く (not in the table): not coded
      - [heat_off]  # 火から下ろす; 半熟状になったら is a state clause
    dropped: [not-procedure]
  - n: 4
    tasks:
      - [transfer, "E:フライパン", "F:卵"]  # 傾ける is not in the table: its E word attaches to 寄せる (transfer)
      - [transfer, "F:チーズ|ピザ用チーズ"]
      - [shape, "T:フライ返し", "E:フライパン"]  # 折りたたむ and 使う are not in the table; their T/E words attach to 形を整える (shape)
    dropped: [not-procedure]
  - n: 5
    tasks:
      - [heat, "C:low"]
      - [bake, "S:30秒"]
      - [transfer, "U:器"]  # 継ぎ目を下にして is not an operation
      - [pour, "A:ケチャップ|トマトケチャップ"]
      - [serve, "F:パセリ"]  # optional clause kept (rule 8)
    dropped: [not-procedure]
