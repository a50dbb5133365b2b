# Gold for k01-torimune-negishio.txt (webstyle7, writer k: recipe-video site captions; written and annotated blind
# from the spec; CC0-1.0). One step a line.
id: k01-torimune-negishio
recipe: k01-torimune-negishio.txt
steps:
  - n: 1
    tasks:
      - [trim, "F:鶏むね肉|鶏肉", "T:フォーク"]   # ? 穴をあける is no operation: its tool attaches to the next task (rule 5); 皮を取り除く as trim
  - n: 2
    tasks:
      - [add, "U:耐熱ボウル", "F:鶏むね肉|鶏肉"]
      - [knead, "A:砂糖", "A:塩"]   # もみ込む; の順に is no code
  - n: 3
    tasks:
      - [pour, "A:酒"]              # かける
      - [cover, "U:ラップ", "S:ふんわりと|ふんわり"]
      - [microwave, "E:電子レンジ|レンジ", "S:3分"]   # 600W is no code (rule 7)
  - n: 4
    tasks:
      - [flip]
      - [cover, "U:ラップ"]         # 再び: sequence word
      - [heat, "S:2分"]             # ? 加熱する with no レンジ written is heat (webstyle6 NOTES 16); さらに: sequence word
  - n: 5
    tasks:
      # ? ラップをしたまま: a state kept, no new cover task (NOTES 7)
      - [rest, "S:10分"]            # 置く with a duration (rule 11)
      - [heat]                      # ? 余熱で火を通す: 火を通す is heat; 余熱 (residual heat) is not 予熱, no C
    dropped: [comment]              # ポイント line, advice worded as an instruction (rule 8)
  - n: 6
    tasks:
      - [cut, "F:長ねぎ"]
  - n: 7
    tasks:
      - [add, "U:ボウル|ボール", "F:長ねぎ", "A:ごま油", "A:鶏ガラスープの素", "F:レモン汁", "A:塩", "A:粗挽き黒こしょう|黒こしょう|こしょう"]   # the group by its header name
      - [mix]                       # 混ぜ合わせる
  - n: 8
    tasks:
      - [cut, "F:@5|鶏むね肉"]      # rule 10; そぎ切り is a cut style
  - n: 9
    tasks:
      - [transfer, "U:器"]
      - [pour, "F:@7"]              # かけたら完成: the temporal clause is the action (rule 3)
