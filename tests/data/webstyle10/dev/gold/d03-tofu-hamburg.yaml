# Gold for d03-tofu-hamburg.txt (webstyle10, writer d: a diet blog; written and annotated blind from the spec;
# CC0-1.0). Group 【A】 named by its mark; the pan sauce made in step 9 is called ソース (no group of that name).
id: d03-tofu-hamburg
recipe: d03-tofu-hamburg.txt
steps:
  - n: 1
    tasks:
      - [wrap, "F:豆腐|木綿豆腐", "T:キッチンペーパー"]   # 包む; paper that blots typed T (section 1)
      - [transfer, "U:耐熱皿"]        # のせる
      - [microwave, "E:レンジ|電子レンジ", "S:2分"]   # 600W: power, not S
      - [drain]                       # ? 水切りする as 水を切る
    dropped: [comment]                # 〜になればOK: a guide
  - n: 2
    tasks:
      - [cut, "F:玉ねぎ"]
      - [add, "U:耐熱容器"]
      - [cover, "U:ラップ"]           # ラップをする
      - [microwave, "E:レンジ|電子レンジ", "S:1分"]
      - [rest]                        # 冷ましておく
  - n: 3
    tasks:
      - [add, "U:ボウル", "F:ひき肉|鶏むねひき肉", "A:塩"]
      - [knead, "S:よく"]             # 練る; 粘りが出るまで: a state
  - n: 4
    tasks:
      - [add, "F:豆腐|木綿豆腐", "F:玉ねぎ", "F:おからパウダー", "F:卵", "A:こしょう"]
      - [mix, "S:しっかり"]           # 手で: no code
  - n: 5
    tasks:
      - [shape]                       # まとめる; 2等分する has no row (webstyle9 NOTES 12)
    dropped: [conditional]            # 〜ときは…足してね
  - n: 6
    tasks:
      - [add, "E:フライパン", "A:オリーブオイル"]
      - [heat, "C:medium"]
      - [transfer, "F:ハンバーグ"]    # 並べる
  - n: 7
    tasks:
      - [bake, "S:3分"]
      - [flip]                        # 焼き色がついたら: a state
      - [add, "A:水"]                 # the bracket (分量外) gives no codes
      - [cover]
  - n: 8
    tasks:
      - [bake, "C:low", "S:6分"]      # 蒸し焼きにする
    dropped: [no-cooking]             # a skewer check
  - n: 9
    tasks:
      - [transfer, "F:ハンバーグ", "U:器"]
      - [add, "E:フライパン", "A:しょうゆ", "A:ラカント", "A:水"]   # A; 同じ: no code
      - [boil]                        # 煮立てる
  - n: 10
    tasks:
      - [transfer, "F:ハンバーグ", "F:大根おろし"]   # のせる; ハンバーグに: a destination (rule 5)
      - [pour, "F:ソース"]            # the sauce of step 9, an intermediate product
  - n: 11
    excluded: comment                 # ポイント：… (a hypothetical 〜と) and a reminder with no verb
