# Gold for f05-botan-nabe.txt (webstyle13, writer f: an angler's / hunter's blog; written and annotated blind from the
# spec; CC0-1.0). Recipe data, steps `1.`, group 【割り下】 named 「割り下の材料」.
id: f05-botan-nabe
recipe: f05-botan-nabe.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:猪肉|猪肉（ロース薄切り）", "T:包丁"]   # 半解凍の状態で: no code; 薄く: not S
    dropped: [comment]
  - n: 2
    tasks:
      - [cut, "F:白菜"]               # ざく切り (elided verb, rule 4)
      - [cut, "F:長ねぎ"]             # 斜め切りにする
      - [trim, "F:しいたけ"]          # 石づきを取る
      - [cut, "T:包丁"]               # ? 飾り包丁を入れる: 包丁を入れる (cut) with the knife coded (webstyle12 隠し包丁)
  - n: 3
    tasks:
      - [cut, "F:ごぼう"]             # ささがき (webstyle12 NOTES 12)
      - [marinate, "A:水"]            # さらす
      - [drain, "U:ザル"]             # ザルにあげる
      - [cut, "F:豆腐"]               # 8等分に切る
  - n: 4
    tasks:
      - [add, "E:土鍋", "A:だし", "A:白味噌", "A:赤味噌", "A:酒", "A:みりん", "A:砂糖"]   # 割り下の材料: the group's members
      - [dissolve, "A:味噌|白味噌|赤味噌"]   # ? 溶かしながら (rule 2); 味噌 names both misos: one code with both as forms
      - [heat, "C:medium"]            # 中火にかける
  - n: 5
    tasks:
      - [boil]                        # 煮立ったら (rule 3)
      - [add, "F:ごぼう", "F:しいたけ", "F:白菜の芯|白菜"]   # ? 白菜の芯: the part named, with 白菜 as a form
      - [simmer, "S:5分"]
  - n: 6
    tasks:
      - [transfer, "F:猪肉|猪肉（ロース薄切り）"]   # ? 広げながら (rule 2): 広げる as written
      - [add]                         # 入れる
    dropped: [comment]                # a tip (〜のがコツ)
  - n: 7
    tasks:
      - [skim]                        # アクを取りながら (rule 2)
      - [simmer, "C:low", "S:20分"]   # 煮込む
  - n: 8
    tasks:
      - [add, "F:白菜の葉|白菜", "F:長ねぎ", "F:豆腐"]
      - [simmer, "S:5分"]             # さらに: not S
  - n: 9
    tasks:
      - [transfer]                    # ? 取り分ける: a compound read by 取る (transfer, rule 4)
      - [sprinkle, "A:粉山椒"]        # ? an optional clause in a sentence with another action is kept (rule 8); 粉山椒 a spice, A
    dropped: [comment]
