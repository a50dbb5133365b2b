# Gold for g06-cheesecake.html (webstyle12, writer g: an AI chatbot's answer posted on a recipe site; written and
# annotated blind from the spec; CC0-1.0). HTML with minified JSON-LD on one line; HowToSteps with `name` (ステップN, a
# title, not annotated) and `text`; HTML entities in the strings (&quot; &amp; &#8451; &#x1f382;), read decoded (NOTES 1).
id: g06-cheesecake
recipe: g06-cheesecake.html
steps:
  - n: 1
    tasks:
      - [transfer, "U:型", "U:クッキングシート"]   # 敷く (a sheet lining a tin, section 1)
      - [heat, "E:オーブン", "C:preheat", "S:170℃"]   # 予熱する (webstyle11 NOTES 23)
    dropped: [not-procedure, comment] # ? "下準備"： a title fused by 「：」 (rule 9); 室温に戻しておく: 戻す in another sense gives no task (webstyle11 NOTES 15), a sentence with no listed verb
  - n: 2
    tasks:
      - [add, "F:ビスケット", "U:ポリ袋"]
      - [crush, "T:めん棒", "S:細かく"]   # 砕く; 細かく on a crush (puripuri-1)
      - [add, "A:溶かしバター"]       # ? 溶かしバター: a noun, no dissolve task
      - [knead, "S:よく"]             # 揉み混ぜる (rule 4: 揉む)
      - [transfer, "U:型"]            # 敷き詰める (rule 4: 敷く things)
      - [rest, "E:冷蔵庫"]            # 冷やす
  - n: 3
    tasks:
      - [add, "U:ボウル", "F:クリームチーズ"]
      - [mix, "T:泡立て器"]           # なめらかになるまで: a state
      - [add, "A:砂糖"]
      - [mix]                         # ? すり混ぜる: すり has no row, the compound read by 混ぜる (webstyle11 すり合わせる)
      - [mix, "F:卵|卵（Mサイズ）"]   # 溶いた卵: a relative clause (rule 12)
      - [add, "F:卵|卵（Mサイズ）", "S:2〜3回"]   # 分ける has no row, its count attaches to the add (webstyle11 h06 3)
      - [mix, "S:よく"]               # その都度 not S
  - n: 4
    tasks:
      - [add, "F:生クリーム", "F:レモン汁"]   # 順に: a sequence; juices typed F (section 1)
      - [mix]
      - [add, "F:薄力粉", "T:茶こし"] # ? ふるい入れる: ふるう has no row, the compound read by 入れる; 最後に not S
      - [mix]                         # 粉っぽさがなくなるまで: a state
  - n: 5
    tasks:
      - [drain, "F:生地", "U:こし器"] # ? 漉しながら (rule 2); a strainer typed U, like ザル
      - [pour, "U:型"]                # 流し入れる
    # ? 型を台に軽く落として空気を抜く: 落とす of a tin onto the counter is not add and 抜く has no row; no task, and 2〜3回, 軽く have no later task
  - n: 6
    tasks:
      - [bake, "E:オーブン", "S:170℃", "S:45〜50分"]
    dropped: [no-cooking]             # ? a doneness check (webstyle11 NOTES 10)
  - n: 7
    tasks:
      - [rest, "E:オーブン", "S:30分"]   # ? 置いて粗熱を取る: one act (rule 2a); 焼き上がったら restates the bake (rule 13)
      - [rest, "U:型", "E:冷蔵庫", "S:一晩"]   # 冷やす; 型のまま: its U word on the rest (webstyle11 h06 10)
  - n: 8
    dropped: [not-procedure, comment, comment]   # "保存"： a title; storage; an allergy note
