# Gold for m06-oyakodon.txt (webstyle11, writer m: a meal-kit instruction card; written and annotated blind from the
# spec; CC0-1.0). 用意するもの in the description; a step reference 「4の具」.
id: m06-oyakodon
recipe: m06-oyakodon.txt
steps:
  - n: 1
    tasks:
      - [crack, "U:ボウル", "F:卵"]   # 割り入れる (rule 4)
      - [mix, "S:軽く"]               # 溶きほぐす; ? 白身を切るように: a simile, not a cut (no task)
      - [cut, "F:三つ葉|三つ葉（緑袋）"]
    dropped: [not-procedure]          # 【準備】
  - n: 2
    tasks:
      - [add, "E:フライパン", "A:たれ|親子丼のたれ|黄袋", "A:水"]   # ? a bought sauce typed A; 小さめの: not coded
      - [heat, "C:medium"]            # 中火にかける
    dropped: [not-procedure]          # 【煮る】
  - n: 3
    tasks:
      - [boil]                        # 煮立ったら (rule 3: another operation came before)
      - [add, "F:玉ねぎ|玉ねぎ スライス（具材パック）", "F:鶏肉|鶏もも肉 角切り（具材パック）"]
      - [flip, "S:時々"]              # 返しながら
      - [simmer, "S:5分"]
      - [heat, "F:鶏肉|鶏もも肉", "S:しっかり"]   # ? 中までしっかり火を通してください: a safety reminder worded as an instruction outside a ※ note; 火を通す is heat (rule 2), comment the other candidate; 中まで: no code
  - n: 4
    tasks:
      - [pour, "F:溶き卵|卵"]         # 2/3量: a quantity
      - [cover]
      - [heat, "C:low", "S:1分"]
    dropped: [not-procedure]          # 【卵でとじる】
  - n: 5
    tasks:
      - [pour, "F:溶き卵|卵"]
      - [heat_off]
      - [rest, "S:30秒"]              # 蒸らす; ? 蓋をしたまま: a state, no cover task
    dropped: [conditional]            # お好みのかたさに調整: 調整する has no row, an option
  - n: 6
    tasks:
      - [transfer, "U:丼", "F:ご飯"]  # 盛る
      - [transfer, "F:@4|具"]         # のせる; すべらせるように: manner, no row
      - [transfer, "F:三つ葉"]        # のせて (the sentence ends できあがりです: kept, it has an action)
    dropped: [not-procedure]          # 【盛り付け】
  - n: 7
    dropped: [comment, conditional]   # information; お好みで調整
