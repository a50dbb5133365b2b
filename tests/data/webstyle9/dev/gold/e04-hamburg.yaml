# Gold for e04-hamburg.txt (webstyle9, writer e: a school 家庭科 調理実習 handout; written and annotated blind from
# the spec; CC0-1.0). Group ＜ソース＞ named 「ソースの材料」 in step 7; two サラダ油 lines told apart by brackets.
id: e04-hamburg
recipe: e04-hamburg.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:玉ねぎ"]
      - [heat, "E:フライパン", "A:油|サラダ油|サラダ油（玉ねぎ用）"]   # 油を熱する
      - [stir_fry]                    # しんなりするまで: a state
      - [transfer, "U:皿"]            # 取り出す
      - [rest]                        # 冷ます
  - n: 2
    tasks:
      - [marinate, "F:パン粉", "F:牛乳"]   # ? ひたす as 浸す; 牛乳 a destination (rule 5)
  - n: 3
    tasks:
      - [add, "U:ボウル", "F:ひき肉|合いびき肉", "A:塩"]
      - [knead, "S:よく"]             # こねる; ねばりが出るまで: a state
      - [add, "F:@1|玉ねぎ", "F:@2|パン粉", "F:卵", "A:こしょう"]   # 1の玉ねぎ, 2のパン粉 (rule 10)
      - [mix]                         # さらに: not S
  - n: 4
    tasks:
      # ? 4等分して: 等分する (dividing the mixture) read as no row, not cut
      # ? 空気を抜く has no row (webstyle8 NOTES 13)
      - [shape]                       # まとめる; 厚さ1.5cmの小判形: a shape
    dropped: [comment]                # ? くぼませる has no row: no action in the sentence
  - n: 5
    tasks:
      - [heat, "E:フライパン", "A:油|サラダ油|サラダ油（焼く用）"]
      - [bake, "C:medium", "S:3分"]
      - [flip, "T:フライ返し"]        # 焼き色がついたら: a state after the bake (rule 2a)
  - n: 6
    tasks:
      - [cover]
      - [bake, "C:low", "S:6分"]      # 蒸し焼きにする
    dropped: [no-cooking]             # a skewer check
  - n: 7
    tasks:
      - [transfer, "F:ハンバーグ", "U:皿"]
      - [add, "E:フライパン", "A:ケチャップ", "A:ウスターソース"]   # ソースの材料: the group ＜ソース＞; 同じ: no code
      - [boil, "S:軽く"]              # 煮立てる
      - [pour, "F:ハンバーグ"]        # かける; ハンバーグに: a food as destination (rule 5)
  - n: 8
    dropped: [not-procedure, no-cooking]   # ? 【ふり返り】 a step title (rule 9, its own sentence); a discussion prompt
