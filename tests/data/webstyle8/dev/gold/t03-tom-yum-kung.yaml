# Gold for t03-tom-yum-kung.json (webstyle8, writer t: a translated foreign-cuisine site; written and annotated blind
# from the spec; CC0-1.0). JSON-LD, recipeInstructions ONE string with newlines: each line one step, its 「①」 the
# step number (NOTES 1).
id: t03-tom-yum-kung
recipe: t03-tom-yum-kung.json
steps:
  - n: 1
    tasks:
      - [peel, "F:エビ|有頭エビ"]     # 殻をむく; 頭を残して: 残す has no row
      - [trim]                        # 背ワタを取る
    dropped: [comment]                # 捨てないで (negated), with a reason
  - n: 2
    tasks:
      - [cut, "F:レモングラス"]       # fresh herbs are F; 斜めに, 3cm: no code
      - [crush, "T:包丁", "S:軽く"]   # 包丁の背で
      - [trim, "F:コブミカンの葉"]    # 筋を取る
      - [cut]                         # ちぎる; the hand is no tool
  - n: 3
    tasks:
      - [add, "E:鍋", "A:水", "F:エビの殻|殻"]
      - [heat, "C:medium"]            # 中火にかける
      - [boil]                        # 沸騰したら (rule 3)
      - [simmer, "S:5分"]             # ? だしを取る: 取る here is neither into something nor a trim, no task
      - [drain, "U:ザル", "F:殻|エビの殻"]   # ? こす (漉す); the shells, the topic, coded on the chain's first task
      - [transfer]                    # 取り出す
  - n: 4
    tasks:
      - [add, "F:レモングラス", "F:コブミカンの葉", "F:ガランガル|ガランガル（カー）", "A:赤唐辛子"]
      - [simmer, "C:low", "S:3分"]    # ほど dropped; 香りを出す has no row
  - n: 5
    tasks:
      - [mix, "A:ナムプリックパオ", "A:ナンプラー"]   # ? 溶き入れる: first verb 溶く (rule 4); ナムプリックパオ (a chilli paste) typed A as a seasoning
      - [add, "F:ミニトマト", "F:シメジ"]
      - [boil]                        # 再び煮立ったら (rule 3)
      - [add, "F:エビ|有頭エビ"]
    dropped: [comment]                # a reason; 火を通しすぎると is hypothetical, 進む has no row
  - n: 6
    tasks:
      - [add, "F:ココナッツミルク"]   # like milk, F
      - [heat, "C:low", "S:1分"]      # 温める; 煮立たせないように: negated
      - [heat_off]
      - [add, "F:ライム汁"]           # juices are F
    dropped: [comment]                # ? a reason that restates the instruction just given (webstyle7 NOTES 4)
  - n: 7
    tasks:
      - [transfer, "U:器"]            # 盛る
      - [cut, "F:パクチー"]           # ちぎった: a relative clause (rule 12)
      - [transfer, "F:パクチー"]      # のせる
    dropped: [comment]                # eating advice
