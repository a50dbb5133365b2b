id: 03-hamburg
recipe: 03-hamburg.txt
# Steps are blank-line separated blocks; the first line of each block is a heading (rule 9).
steps:
  - n: 1
    tasks:
      - [cut, "F:玉ねぎ"]
      - [add, "U:耐熱容器"]
      # レンジで加熱する is microwave; レンジ is still coded as the E it names (as 弱火にする keeps C:low)
      - [microwave, "E:レンジ|電子レンジ", "S:2分"]
      - [rest]                      # 粗熱を取る
    dropped: [not-procedure, comment]   # heading 下ごしらえ; ラップはしなくてOK (no action)
  - n: 2
    tasks:
      - [add, "U:ボウル", "F:ひき肉|合いびき肉", "A:塩こしょう"]
      - [knead, "S:よく"]           # 練る; 粘りが出るまで is a state clause
      - [add, "F:@1|玉ねぎ", "F:パン粉", "F:牛乳", "F:卵"]
      - [mix]                       # さらに is a sequence word, not S
    dropped: [not-procedure]
  - n: 3
    tasks:
      # 4等分にする and 空気を抜く are not operations in the table
      - [shape]
    dropped: [not-procedure, comment]   # heading 成形する; the くぼませておくと… advice
  - n: 4
    tasks:
      - [heat, "E:フライパン", "A:サラダ油"]
      - [transfer, "F:@3"]
      - [bake, "C:medium", "S:3分"]
      # 焼き色がついたら is a state clause, not a second bake
      - [flip]
      - [cover]
      - [bake, "C:low", "S:8分"]    # 蒸し焼きにする
      - [transfer, "U:お皿|皿"]
    dropped: [not-procedure]        # heading 焼く (an operation word, but a title)
  - n: 5
    tasks:
      - [add, "E:フライパン", "A:ケチャップ", "A:ウスターソース", "A:水"]
      - [simmer, "C:medium", "S:1分"]
      # ハンバーグ is a food named as a destination; ソース is the step's own intermediate product
      - [pour, "F:ハンバーグ", "F:ソース"]
    dropped: [not-procedure]        # heading ソース
