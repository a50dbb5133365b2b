# Gold for b06-ebichiri.txt (written for this project, CC0-1.0). Blank-line separated step blocks.
id: b06-ebichiri
recipe: b06-ebichiri.txt
steps:
  - n: 1
    tasks:
      - [trim, "F:えび|むきえび", "T:竹串"]  # the removed 背ワタ is not coded
      - [add, "U:ボウル"]
      - [sprinkle, "A:塩", "F:片栗粉"]
      - [knead, "S:やさしく"]  # ? やさしく taken as a manner adverb (like そっと); 手で names no tool code
      - [wash, "A:流水", "S:しっかり"]  # compound 洗い流す: first verb (rule 4); ? running water coded as water (A), the medium of the wash; the state clause's foods are not coded
    dropped: [not-procedure, conditional, comment, comment]  # 〜てしまったら: an action only if the vein breaks; the POINT line's two sentences
  - n: 2
    tasks:
      - [wipe, "T:キッチンペーパー", "F:えび|むきえび", "S:しっかり"]  # compound 拭き取る is listed (wipe); 水気 not coded (rule 6)
    dropped: [not-procedure, comment, comment]  # 押さえましょう: advice, and 押さえる is not in the table
  - n: 3
    tasks:
      - [transfer, "F:えび|むきえび", "U:ボウル"]  # 戻す is listed under transfer
      - [add, "A:塩", "A:酒"]  # only the members of (a) that the sentence names
      - [knead, "S:軽く"]
      - [add, "F:卵白"]
      - [knead]  # さらに is a sequence word
      - [sprinkle, "F:片栗粉"]
      - [rest, "S:10分"]  # 置く with a duration (rule 11)
    dropped: [not-procedure, comment, comment, comment]  # heading (下味をつける); the chef's 〜ことで explanation; the 〜を目安にしてください tip; the leftover egg white remark
  - n: 4
    tasks:
      - [cut, "F:長ねぎ", "F:しょうが", "F:にんにく"]
      - [mix, "U:ボウル", "A:トマトケチャップ", "A:鶏ガラスープ", "A:砂糖", "A:酢", "A:しょうゆ"]  # (b) expands; 合わせる is mix
    dropped: [not-procedure, comment, comment]
  - n: 5
    tasks:
      - [add, "E:フライパン", "A:サラダ油"]
      - [heat, "C:medium"]
      - [transfer, "F:えび|むきえび"]
      - [bake]  # 焼き色がついたら after a transfer: a task (rule 13)
      - [flip]
      - [bake]  # 色が変わるまで is a state clause
      - [transfer, "T:キッチンペーパー", "U:バット"]  # relative clause 敷いた (敷く things: transfer) with its head noun (rule 12); paper that blots oil is T
      - [transfer, "U:バット"]  # 取り出す
      - [drain]  # noun+する 油切りをする (油を切る)
    dropped: [not-procedure, conditional, comment, comment, comment]  # 〜場合は; the reassurance (negated 火を通す), the reason for taking the prawns out, the ※ warning
  - n: 6
    tasks:
      - [wipe, "E:フライパン", "T:キッチンペーパー", "S:軽く"]
      - [add, "A:サラダ油"]
      - [stir_fry, "F:しょうが", "F:にんにく", "A:豆板醤", "C:low"]
      - [add, "A:トマトケチャップ", "A:鶏ガラスープ", "A:砂糖", "A:酢", "A:しょうゆ"]
      - [heat, "C:medium"]
      - [boil]
    dropped: [not-procedure, comment, comment]  # ? 必ず弱火で炒めてください repeats the instruction just given as a warning: comment; the 〜ことで explanation
  - n: 7
    tasks:
      - [add, "F:長ねぎ", "F:@5|えび|むきえび"]
      - [simmer, "S:さっと"]  # 煮からめる is simmer
      - [mix, "F:水溶き片栗粉", "S:よく"]  # 水溶き片栗粉 is a single list item here, not a group; もう一度 is a sequence word, not S
      - [pour]
      - [pour, "A:ごま油"]  # とろみがついたら is a state clause
      - [heat_off]
    dropped: [not-procedure, comment, conditional, comment]  # 〜のが大切です; 〜場合は; the ※ note (〜とよいでしょう)
  - n: 8
    tasks:
      - [transfer, "U:器"]
      - [serve, "F:レタス"]  # optional clause inside a sentence with another action is kept (rule 8); not in the list
    dropped: [not-procedure, comment, comment, comment, reference, comment]  # eating advice, two serving suggestions, the pointer to another recipe, the credit line (rule 16)
