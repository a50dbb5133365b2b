# Gold for b09-buri-daikon.txt (written for this project, CC0-1.0). Blank-line separated step blocks.
id: b09-buri-daikon
recipe: b09-buri-daikon.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:大根"]
      - [peel, "S:厚めに"]
      - [cut]  # 切り込みを入れる; 十字 is the shape of the cut
      - [add, "E:鍋", "F:大根", "A:米のとぎ汁"]  # ? rice-washing water typed A (a cooking liquid, like water)
      - [heat, "C:medium"]
      - [boil]
      - [heat, "C:low"]
      - [parboil, "T:竹串", "S:20分"]  # the skewer of the state clause (竹串が通るまで) attaches to the next task (rule 5, as 箸 in puripuri-3); すっと is inside the state clause (rule 11)
      - [wash]  # ゆで上がったら restates the parboil just instructed (rule 13): no task; 水洗いする is wash
      - [drain, "U:ザル"]
    dropped: [not-procedure, comment, conditional]  # POINT explanation; 〜場合は alternative
  - n: 2
    tasks:
      - [cut, "F:ぶり|ぶりのあら"]
      - [transfer, "U:ザル"]
      - [pour, "A:熱湯"]  # boiling water is water (A); not in the list
      - [transfer, "A:冷水"]  # 冷水にとる: 取る into something is transfer; 表面が白くなったら is a state clause; すぐに is a sequence word
      - [wash, "S:ていねいに"]  # ? compound 洗い流す is wash; what is washed off (うろこ, 血合い) is not coded, as for drain/wipe/skim; 指で names no tool code
      - [wipe, "T:キッチンペーパー"]
    dropped: [not-procedure, comment]
  - n: 3
    tasks:
      - [cut, "F:しょうが"]
      - [add, "E:鍋", "A:水", "A:酒", "A:砂糖", "A:みりん", "F:しょうが"]  # group A expands
      - [heat, "C:high"]
      - [boil]
      - [add, "F:ぶり|ぶりのあら"]
      - [boil]  # 再び煮立ったら after an add: a task
      - [skim]
      - [add, "F:@1|大根"]
      - [cover, "U:落とし蓋"]  # ? the drop lid typed U (it sits on the food like a cover); plain 蓋 is not coded (puripuri-1)
      - [simmer, "C:medium", "S:15分"]
    dropped: [not-procedure]
  - n: 4
    tasks:
      - [add, "A:しょうゆ"]
      - [cover, "U:落とし蓋"]
      - [simmer, "S:15分"]  # さらに is a sequence word
      - [cover, "U:落とし蓋"]  # 蓋を取る is a listed cover
      - [pour, "F:煮汁", "T:スプーン"]  # the recipe's own 煮汁 is F
      - [simmer]  # 煮詰める; 半量程度になるまで is a state clause
      - [flip, "F:ぶり|ぶりのあら", "F:大根"]  # 上下を返す
      - [simmer, "F:煮汁"]  # 煮汁が煮詰まったら after a flip: intransitive temporal clause, codes its subject (rule 14)
      - [heat_off]
      - [rest, "S:しばらく"]  # 冷ます; そのまま is not S, しばらく is a duration adverb
    dropped: [not-procedure, comment, comment]  # ? the second (時間があれば…とよりおいしくなります) is worded as a remark, so comment rather than conditional
  - n: 5
    tasks:
      - [heat, "C:low"]  # 温め直す (rule 15)
      - [transfer, "F:ぶり|ぶりのあら", "F:大根", "U:器"]
      - [pour, "F:煮汁"]
    dropped: [not-procedure, conditional]  # the only action is お好みで (rule 8)
