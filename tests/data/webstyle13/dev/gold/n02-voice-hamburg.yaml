# Gold for n02-voice-hamburg.txt (webstyle13, writer n: email newsletters and voice-assistant readouts; written and
# annotated blind from the spec; CC0-1.0). Recipe data, steps `1.`, each step read out as 「ステップN。」 first (a
# heading, not-procedure: NOTES 6) and prompts to the listener (no-cooking: NOTES 7); group ＜ソース＞.
id: n02-voice-hamburg
recipe: n02-voice-hamburg.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:玉ねぎ"]
      - [add, "U:耐熱容器"]
      - [cover, "U:ラップ"]           # ラップをかける
      - [microwave, "E:電子レンジ", "S:2分"]
      - [rest]                        # 冷ましておく
    dropped: [not-procedure]          # ? ステップ1。
  - n: 2
    tasks:
      - [pour, "F:パン粉", "F:牛乳"]  # かける; パン粉に: a destination food; しとらせる has no row
    dropped: [not-procedure, no-cooking]   # ? a prompt to say 「次」
  - n: 3
    tasks:
      - [add, "U:ボウル", "F:ひき肉|合いびき肉", "A:塩", "A:こしょう", "A:ナツメグ"]   # nutmeg a spice, A
      - [knead, "S:よく"]             # 練る; 粘りが出るまで: a state
    dropped: [not-procedure]
  - n: 4
    tasks:
      - [add, "F:@1|玉ねぎ", "F:@2|パン粉", "F:卵"]   # rule 10
      - [mix]                         # さらに: not S
    dropped: [not-procedure]
  - n: 5
    tasks:
      - [cut, "F:生地"]               # ? 2等分する (webstyle12 NOTES 12); つける, 抜く have no row
      - [shape]                       # 丸める; キャッチボールするように: a simile; 小判形: a shape
    dropped: [not-procedure]
  - n: 6
    tasks:
      - [add, "E:フライパン", "A:サラダ油"]
      - [heat, "C:medium"]
      - [transfer, "F:生地"]          # 並べる
    dropped: [not-procedure, comment] # ? くぼませる has no row (webstyle12 NOTES 15): a sentence with no action
  - n: 7
    tasks:
      - [bake, "S:3分"]               # 焼き色がつくまで: a state
    dropped: [not-procedure, no-cooking]   # ? the timer question
  - n: 8
    tasks:
      - [flip, "T:フライ返し"]
      - [add, "A:水"]                 # 加えたら: an instructed add in a temporal clause (rule 3)
      - [cover]
      - [bake, "C:low", "S:8分"]      # 蒸し焼きにする
    dropped: [not-procedure]
  - n: 9
    tasks:
      - [transfer, "F:ハンバーグ", "U:お皿|皿"]   # 取り出す
    dropped: [not-procedure, no-cooking]   # ? a doneness check with a skewer
  - n: 10
    tasks:
      - [add, "E:フライパン", "A:ケチャップ", "A:ウスターソース"]   # 同じ: no code
      - [boil]                        # ひと煮立ちさせる (webstyle12 NOTES 12)
      - [pour, "F:ハンバーグ"]        # ハンバーグにかける: a destination food
    dropped: [not-procedure, not-procedure, comment]   # ステップ10。; 以上でレシピは終わりです (完成); お疲れさまでした
