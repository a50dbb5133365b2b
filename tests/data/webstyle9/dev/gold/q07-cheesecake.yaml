# Gold for q07-cheesecake.txt (webstyle9, writer q: a Q&A forum answer describing a procedure in prose; written and
# annotated blind from the spec; CC0-1.0). Steps as unnumbered blank-line blocks, long sentences; a water bath in the
# oven; the answerer's diagnosis inside the baking step.
id: q07-cheesecake
recipe: q07-cheesecake.txt
steps:
  - n: 1
    tasks:
      - [transfer, "U:型", "U:クッキングシート"]   # 敷く (things); ? 型 typed U; クッキングシート that lines typed U (section 1); まず: not S
    dropped: [conditional]            # 底取れの型なら…包んでおくと…: an option, worded as advice
  - n: 2
    tasks:
      - [add, "F:ビスケット", "U:ポリ袋"]   # 土台は: a topic (a food word with no ingredient line, not coded)
      - [crush, "T:めん棒"]           # 砕く; 細かく: not S
      - [dissolve, "A:バター|バター（土台用）"]   # 溶かしたバター: a relative clause (rule 12)
      - [mix, "A:バター|バター（土台用）", "S:よく"]
      - [transfer, "U:型"]            # ? 敷きつめる: a compound, the first verb 敷く (rule 4); 型の底に: 型 coded
      - [rest, "E:冷蔵庫", "S:15分"]  # 冷やす; 〜ておく
    dropped: [comment]                # advice (〜と崩れにくい)
  - n: 3
    tasks:
      - [transfer, "F:クリームチーズ"]   # ? 室温に戻す: the listed 戻す as written (webstyle8 NOTES 11b, as e02's もどす); 〜ておく
    dropped: [conditional]            # 急ぐときは…温めてもいいですが…
  - n: 4
    tasks:
      - [add, "U:ボウル", "F:クリームチーズ"]
      - [knead, "T:ゴムべら"]         # 練る; なめらかになるまで: a state
      - [add, "A:砂糖"]
      - [mix]                         # すり混ぜる (webstyle8 NOTES 12)
      - [mix, "F:卵"]                 # 溶いた卵: a relative clause (rule 12)
      - [add, "F:卵", "S:3回"]        # 3回に分けて (webstyle8 NOTES 16)
      - [mix, "T:泡立て器", "S:よく"] # そのつど: no code
  - n: 5
    tasks:
      - [add, "F:生クリーム", "F:レモン汁"]
      - [mix]
      - [add, "F:薄力粉"]             # ふるい入れる (webstyle8 NOTES 12); 最後に: not S
      - [mix]                         # 粉が見えなくなるまで: a state
  - n: 6
    tasks:
      - [pour, "F:生地", "U:型"]      # 流し入れる
      # ? 台に軽く2、3回落として空気を抜く: 落とす (tapping the tin on the counter) is not 落とす into; 空気を抜く has no row: no task
  - n: 7
    tasks:
      - [transfer, "U:天板", "U:型"]  # のせる
      - [pour, "U:天板", "A:お湯|湯"] # 注ぐ; 1cmほど: a quantity
      - [heat, "E:オーブン", "C:preheat", "S:160℃"]   # ? 予熱したオーブン: a relative clause with its own task (rule 12), C:preheat as l06
      - [bake, "E:オーブン", "S:50分"]
    dropped: [comment]                # the diagnosis
  - n: 8
    tasks:
      # 焼き上がったら: restates the bake just instructed (rule 13)
      - [rest, "E:オーブン", "S:1時間"]   # 冷ます; そのまま: no code
      - [add, "E:冷蔵庫"]             # 入れる; 型ごと: ? 型 not coded (ごと)
      - [rest, "S:一晩"]              # 冷やす
    dropped: [comment]                # an opinion
