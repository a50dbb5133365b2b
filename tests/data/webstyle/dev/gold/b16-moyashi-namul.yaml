# Gold for b16-moyashi-namul.txt (written for this project, CC0-1.0). One step a line.
id: b16-moyashi-namul
recipe: b16-moyashi-namul.txt
steps:
  - n: 1
    tasks:
      - [wash, "F:もやし", "S:さっと"]  # 水洗いする
      - [add, "U:耐熱ボウル"]
      - [cover, "U:ラップ", "S:ふんわり"]  # ? ラップをかける taken as the listed ラップをする
      - [microwave, "E:電子レンジ", "S:2分"]  # 電子レンジで加熱する; 600W is power
    dropped: [conditional]  # ? 〜場合は (with 〜ましょう); the judgement makes it conditional
  - n: 2
    tasks:
      - [drain, "U:ザル"]  # ザルにあげる
      - [rest]  # 粗熱を取る
      - [drain, "S:ぎゅっと"]  # 手で names no tool code
    dropped: [comment]
  - n: 3
    tasks:
      - [transfer, "U:ボウル"]  # 戻す is a listed transfer
      - [add, "A:ごま油", "A:鶏ガラスープの素", "A:塩", "F:おろしにんにく", "F:白いりごま"]
      - [mix, "S:よく"]  # 和える
      - [rest]  # 味がなじんだら after a mix: a task (rule 14)
      - [transfer, "U:器"]
    dropped: [comment]  # 〜と…おいしくなります
