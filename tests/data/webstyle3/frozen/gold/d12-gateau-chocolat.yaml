# Gold for d12-gateau-chocolat.txt (batch B, written and annotated blind from the spec by helper H8; CC0-1.0).
id: d12-gateau-chocolat
recipe: d12-gateau-chocolat.txt
steps:
  - n: 1
    tasks:
      - [transfer, "U:型", "U:クッキングシート"]   # lining sheet: U
      - [mix, "F:薄力粉", "F:ココアパウダー"]     # group named by its name; the sifting verb is not in the table
      - [heat, "E:オーブン", "S:170℃"]            # the preheat verb is the operation itself: no C (as puripuri-6 step 3)
    dropped: [not-procedure]   # 下準備 heading
  - n: 2
    tasks:
      - [cut, "F:チョコレート|製菓用チョコレート"]
      - [add, "U:耐熱ボウル", "A:バター|無塩バター"]
      - [microwave, "E:電子レンジ", "S:1分30秒"]
      - [transfer]
      - [mix, "T:ゴムベラ"]
      - [dissolve]               # intransitive temporal clause with no subject written (rule 14)
      - [add, "F:生クリーム"]
      - [mix]
  - n: 3
    tasks:
      - [mix, "U:ボウル", "F:卵"]
      - [add, "A:グラニュー糖"]
      - [whisk, "T:ハンドミキサー", "S:5分"]
  - n: 4
    tasks:
      - [add, "F:@3", "F:@2"]    # the reference named as a destination is an F code (rules 5, 10)
      - [mix, "T:泡立て器", "S:ぐるぐると"]
      # the divide verb is not in the table: its count attaches to the next task
      - [sprinkle, "F:薄力粉", "F:ココアパウダー", "S:2回"]   # sprinkle-in compound (rule 4)
      - [mix, "T:ゴムベラ", "S:さっくりと"]
  - n: 5
    tasks:
      - [pour, "U:型", "F:生地"]
      - [bake, "E:オーブン", "C:preheat", "S:35〜40分"]   # ? preheated-before-the-oven read like heated-before-cookware (rule 5): C:preheat, no task
    dropped: [not-procedure]   # doneness check (as puripuri-6 step 4)
  - n: 6
    tasks:
      - [rest]
      - [transfer, "U:型"]
      - [wrap, "U:ラップ"]
      - [rest, "E:冷蔵庫", "S:ひと晩"]
    dropped: [conditional]   # only action is optional (rule 8)
