# Gold for k06-sake-tamago-chahan.txt (webstyle7, writer k: recipe-video site captions; written and annotated blind
# from the spec; CC0-1.0). One step a line.
id: k06-sake-tamago-chahan
recipe: k06-sake-tamago-chahan.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:長ねぎ"]
  - n: 2
    tasks:
      - [crack, "U:ボウル|ボール", "F:卵"]   # 割り入れる (rule 4)
      - [mix]                       # 溶きほぐす
  - n: 3
    tasks:
      - [add, "F:ごはん|ごはん（温かいもの）", "F:@2"]   # 温かい: an adjective; 2に: a reference as destination (webstyle6 NOTES 15)
      - [mix]                       # ? からめるように: a manner simile, no task, its food not coded (NOTES 9)
  - n: 4
    tasks:
      - [add, "E:フライパン", "A:サラダ油"]
      - [heat, "C:high"]
  - n: 5
    tasks:
      - [add, "F:@3"]
      - [mix, "T:木べら|ヘラ"]      # ほぐす (mix)
      - [stir_fry, "S:2分"]
  - n: 6
    tasks:
      # パラパラになったら: a state (〜になる), no task
      - [add, "F:鮭フレーク", "F:長ねぎ"]
      - [stir_fry, "S:1分"]
  - n: 7
    tasks:
      - [add, "A:鶏ガラスープの素", "A:塩こしょう"]   # group ★
      - [stir_fry, "S:手早く"]      # 炒め合わせる
      - [pour, "A:しょうゆ"]        # 回し入れる; 鍋肌 is a part, not coded
  - n: 8
    tasks:
      # 香りが立ったら: a state clause (rule 2b)
      - [heat_off]
      - [transfer, "U:器"]
    dropped: [comment]              # ポイント line (〜ておくことで…仕上がります)
