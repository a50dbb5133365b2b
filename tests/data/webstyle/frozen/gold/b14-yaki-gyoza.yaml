# Gold for b14-yaki-gyoza.txt (written for this project, CC0-1.0). Blank-line separated step blocks.
id: b14-yaki-gyoza
recipe: b14-yaki-gyoza.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:キャベツ"]
      - [add, "U:ボウル"]
      - [sprinkle, "A:塩"]
      - [mix, "S:ざっと"]  # 全体 is not a code
      - [rest, "S:10分"]  # 置く with a duration (rule 11); しんなりしたら is a state clause
      - [wrap, "T:キッチンペーパー"]  # paper used to hold and squeeze: T
      - [drain, "S:ぎゅっと"]  # 絞る; 水気 not coded
    dropped: [not-procedure, comment, comment, comment]  # heading; three POINT sentences
  - n: 2
    tasks:
      - [cut, "F:にら"]
      - [cut, "F:長ねぎ"]
    dropped: [not-procedure, comment, comment]
  - n: 3
    tasks:
      - [add, "U:ボウル", "F:ひき肉|豚ひき肉", "A:しょうゆ", "A:酒", "A:ごま油", "A:鶏ガラスープの素", "F:おろしにんにく", "F:おろししょうが", "F:片栗粉"]  # group A expands in list order
      - [knead, "S:よく"]  # compound 練り混ぜる: first verb 練る (rule 4); 粘りが出るまで is a state clause
      - [add, "F:@1|キャベツ", "F:@2"]
      - [mix]
    dropped: [not-procedure, comment, comment]  # two 〜と…なります tips (the second names ラップ and 休ませる but is a tip)
  - n: 4
    tasks:
      - [transfer, "F:餃子の皮", "F:肉だね"]  # the wrapper named as destination (rule 5); 肉だね is the step-3 intermediate, not in the list; 小さじ山盛り1杯 is a quantity
      - [spread, "F:皮|餃子の皮", "A:水"]
      - [wrap]  # 折る, 作る, 閉じる are not in the table; しっかり sits in the 閉じる clause with no later task in the sentence; 手前の皮 is a food of a non-operation clause
      - [wrap]  # ? 同様に (likewise) read as a reference to the method, not an S adverb
      - [transfer, "U:クッキングシート", "U:バット"]  # relative clause 敷いた (敷く things: transfer) with its head noun (rule 12); sheet that lines: U
      - [transfer, "U:バット"]
    dropped: [not-procedure, comment, comment, comment, comment, comment]  # five tips; the last (苦手な方は…でも大丈夫です) is worded as a remark, not a conditional instruction
  - n: 5
    tasks:
      - [add, "E:フライパン", "A:サラダ油"]  # 油をひく
      - [transfer, "F:餃子"]  # ? the dumplings, the intermediate of step 4 (F); 放射状に is an arrangement, not S
      - [heat, "C:medium"]
      - [bake, "S:うっすら"]  # ? 焼き色がついたら after a heat: an intransitive temporal clause of bake, a task (rules 3, 13); うっすら qualifies it
      - [mix, "S:よく", "A:水", "F:薄力粉"]  # relative clause よく混ぜた (rule 12); its head 羽根の素 is a named group and expands
      - [pour, "A:水", "F:薄力粉"]
      - [cover]
      - [bake, "C:medium", "S:5分"]  # 蒸し焼きにする; ? 強めの中火 taken as medium like 弱めの中火; すぐに is a sequence word
      - [cover]  # ? 蓋を外す taken as the listed 蓋を取る (uncover), not trim; the sound and water clauses are states (パチパチと not coded)
      - [pour, "A:ごま油", "E:フライパン"]
      - [bake, "S:1〜2分"]  # カリッとするまで is a state clause
    dropped: [not-procedure, comment, comment, conditional, comment, comment]  # 〜ていたら is optional; the ※ note and its 〜とよいでしょう follow-up
  - n: 6
    tasks:
      - [heat_off]
      - [flip, "U:皿", "E:フライパン"]  # かぶせる is not in the table (as in puripuri-6): its U word attaches to ひっくり返す; フライパンごと names the pan
      - [transfer]
      - [mix, "A:酢", "A:しょうゆ", "A:ラー油", "F:たれ"]  # relative clause 合わせた with its head noun たれ (not a list group here: F)
      - [serve, "F:たれ"]
    dropped: [not-procedure, comment, comment, reference, comment, conditional]  # ? the freezing sentence is worded as a possibility (〜保存できます): comment; 〜ときは alternative: conditional
