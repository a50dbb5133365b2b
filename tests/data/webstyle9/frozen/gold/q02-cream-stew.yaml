# Gold for q02-cream-stew.txt (webstyle9, writer q: a Q&A forum answer describing a procedure in prose; written and
# annotated blind from the spec; CC0-1.0). Step numbers 「(1)」; opinions, the answerer's own habit, an alternative
# step at the end.
id: q02-cream-stew
recipe: q02-cream-stew.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:鶏肉|鶏もも肉"]      # ひと口大: a size
      - [sprinkle, "A:塩こしょう"]    # ふる; 少々: a quantity; （分量外）: an aside (rule 1); 〜ておく
      - [cut, "F:野菜"]               # 食べやすく: not S
      - [cut, "F:ブロッコリー"]       # 小房に分ける
  - n: 2
    excluded: comment                 # ? 〜ておくと色がきれい: advice (rule 8), and the answerer's habit (電子レンジで…ことが多い)
  - n: 3
    tasks:
      - [add, "E:鍋", "A:バター"]     # 厚手の: no code
      - [dissolve, "C:medium"]        # 溶かす; 弱めの中火 is medium
      - [bake, "F:鶏肉|鶏もも肉"]     # 皮目から
  - n: 4
    tasks:
      - [add, "F:玉ねぎ", "F:にんじん", "F:じゃがいも"]
      - [stir_fry]                    # バターが全体にからむまで: a state (からむ, intransitive, is not 絡める)
  - n: 5
    tasks:
      - [heat_off]                    # いったん: not S
      - [sprinkle, "F:薄力粉"]        # ふり入れる (rule 4); 全体に: no code
      - [mix]                         # 粉が見えなくなるまで: a state
    dropped: [comment]                # a reason (火を止めるのが…ポイント)
  - n: 6
    tasks:
      - [add, "A:水", "A:コンソメ"]
      - [heat, "C:medium"]            # 中火にかける; 再び: not S
      - [boil]                        # 煮立ったら
      - [heat, "C:low"]
      - [cover]
      - [simmer, "S:15分"]            # 煮込む
  - n: 7
    tasks:
      - [add, "F:牛乳", "S:少しずつ"] # 加えながら
      - [mix]
      - [heat, "S:5分"]               # 温める; 沸騰させないように: negated; ほど dropped
      - [season, "A:塩", "A:こしょう"]
      - [add, "F:ブロッコリー"]
  - n: 8
    dropped: [conditional, comment]   # an alternative (豆乳でもできますが…), and the answerer's sign-off
