# Gold for b20-oyakodon.txt (written for this project, CC0-1.0). One step a line.
id: b20-oyakodon
recipe: b20-oyakodon.txt
steps:
  - n: 1
    tasks:
      - [trim, "F:鶏肉|鶏もも肉"]  # the removed skin (皮) is not coded
      - [cut, "F:身|鶏もも肉"]  # a food part named alone, coded like 白身|卵
      - [cut, "F:玉ねぎ"]  # parallel construction, verb elided after 薄切り
      - [cut, "F:三つ葉"]
  - n: 2
    tasks:
      - [crack, "F:卵", "U:ボウル"]  # compound 割りほぐす: first verb 割る (rule 4)
    dropped: [comment]
  - n: 3
    tasks:
      - [add, "E:フライパン", "A:だし汁", "A:しょうゆ", "A:みりん", "A:砂糖"]  # header 【A（割下）】: group A
      - [heat, "C:medium"]
      - [boil]
      - [add, "F:鶏肉|鶏もも肉", "F:玉ねぎ"]
      - [boil]  # 再び煮立ったら after an add: a task
      - [heat, "C:medium"]  # 弱めの中火にする
      - [simmer, "S:4分"]  # 火が通るまで is a state clause
      - [skim]  # 途中で is a sequence word
  - n: 4
    tasks:
      - [pour, "F:溶き卵|卵"]  # ? the noun 溶き卵 (the step-2 eggs) gives no mix task of its own; 2/3量 is a quantity
      - [mix, "T:菜箸", "S:軽く"]
      - [cover]
      - [simmer, "S:30秒"]
      - [pour, "F:溶き卵|卵"]  # 半熟状になったら is a state clause
      - [heat_off]  # すぐに is a sequence word
    dropped: [comment]  # the ※ note
  - n: 5
    tasks:
      - [cover]
      - [rest, "S:30秒"]  # 蒸らす
      - [transfer, "U:どんぶり", "F:ご飯|温かいご飯"]  # relative clause 盛った with its head noun (rule 12)
      - [transfer, "F:ご飯|温かいご飯"]  # のせる; the rice named as destination (ご飯の上に); すべらせるように is not an operation
      - [sprinkle, "F:三つ葉"]
    dropped: [conditional]  # only action is お好みで (rule 8)
