# Gold for q06-omurice.txt (webstyle9, writer q: a Q&A forum answer describing a procedure in prose; written and
# annotated blind from the spec; CC0-1.0). Step numbers 「1)」; three step titles fused to the first sentence by a
# full-width space (rule 9).
id: q06-omurice
recipe: q06-omurice.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:鶏肉|鶏もも肉"]      # 1.5cm角に, the verb shared (rule 4)
      - [cut, "F:玉ねぎ"]
      - [drain, "F:マッシュルーム|マッシュルーム（缶）"]   # 缶汁をきる (汁を切る); 〜ておく
    dropped: [not-procedure]          # the heading 下ごしらえ
  - n: 2
    tasks:
      - [dissolve, "E:フライパン", "A:バター"]
      - [stir_fry, "F:鶏肉|鶏もも肉", "F:玉ねぎ", "C:medium"]
      # 肉の色が変わったら: a state
      - [add, "F:マッシュルーム|マッシュルーム（缶）"]
      - [add, "A:ケチャップ"]
      - [stir_fry, "S:1分"]           # ほど dropped
      # ? 水分をとばす: 飛ばす is boil only for alcohol (section 3); no task
    dropped: [not-procedure]          # the heading チキンライスを作る
  - n: 3
    tasks:
      - [add, "F:ご飯|温かいご飯"]    # ここに: no code
      - [stir_fry, "T:木べら"]        # 炒め合わせる; 切るように: a manner clause (no cut, as l03)
      - [season, "A:塩", "A:こしょう"]
    dropped: [comment]                # advice (〜のがコツです)
  - n: 4
    tasks:
      - [transfer, "F:チキンライス", "U:お皿|皿"]   # 取り出す; いったん: not S
      - [wipe, "E:フライパン", "T:キッチンペーパー"]   # 拭く; きれいに: ? not S (the result, not manner)
  - n: 5
    tasks:
      - [add, "U:ボウル", "F:卵", "F:牛乳"]
      - [mix, "S:よく"]               # 溶きほぐす
      - [add, "E:フライパン", "A:油|サラダ油"]
      - [heat, "C:medium", "S:よく"]
      - [pour, "F:卵液", "S:一気に"]  # 流し入れる
      # ? フライパンを回して: 回す has no row here (not the mixer sense), its E word attaches to the next task (rule 5)
      - [transfer, "E:フライパン"]    # 広げる; 薄く: not S
    dropped: [not-procedure]          # the heading 卵を焼く
  - n: 6
    tasks:
      # 表面が半熟になったら: a state
      - [heat, "C:low"]
      - [transfer, "F:チキンライス"]  # のせる; 真ん中に細長く: place and shape, no code
  - n: 7
    tasks:
      # ? 卵の両端をチキンライスにかぶせ: かぶせる has no row (not a lid over a pan); its T word attaches to the next task (rule 5); 柄を持ち替える: no row
      - [flip, "T:フライ返し", "E:フライパン", "U:皿"]   # ? ひっくり返すようにして移す read as flip then transfer (both listed, rule 2); フライパンの柄 in the no-operation clause attaches here (rule 5)
      - [transfer]                    # 移す
    dropped: [comment, conditional]   # 正直、ここは慣れです。 / 破れても…かぶせて…整えれば: an option for a failed wrap
  - n: 8
    tasks:
      - [pour, "A:ケチャップ|ケチャップ（仕上げ用）"]   # かける; 仕上げに: no code
    dropped: [conditional]            # 〜が好きな方は…でもどうぞ
