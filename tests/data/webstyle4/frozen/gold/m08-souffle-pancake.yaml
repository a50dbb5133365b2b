# Gold for m08-souffle-pancake.txt (webstyle4, writer m: recipe media; written and annotated blind from the spec; CC0-1.0).
# Steps are blocks separated by blank lines; each line of a block ends a sentence.
id: m08-souffle-pancake
recipe: m08-souffle-pancake.txt
steps:
  - n: 1
    tasks:
      - [add, "U:ボウル|ボール", "F:卵黄", "F:牛乳"]
      - [mix, "T:泡立て器"]
      - [add, "F:薄力粉"]   # ? sift-in compound: the sift verb has no operation, the 入れる half decides (NOTES 10)
      - [mix]               # the until-smooth clause is a state clause
    dropped: [not-procedure]   # heading on its own line
  - n: 2
    tasks:
      - [add, "U:ボウル|ボール", "F:卵白"]   # 別の is no code
      - [whisk, "T:ハンドミキサー", "S:軽く"]
      - [add, "A:グラニュー糖", "S:3回"]     # 3回に分けて: a count (rule 7)
      - [whisk, "S:しっかり"]                # the peaks clause is a state clause; its adverb is not coded (rule 11)
    dropped: [not-procedure, comment]   # heading; POINT line
  - n: 3
    tasks:
      - [add, "F:@1", "F:メレンゲ"]          # a reference as destination is an F code; 1/3量 is a quantity
      - [mix, "T:泡立て器", "S:よく"]
      - [add, "F:メレンゲ", "S:2回"]         # 残り is a quantity
      - [mix, "T:ゴムベラ|ヘラ", "S:さっくりと|さっくり"]   # the scoop-from-the-bottom clause has no listed verb
  - n: 4
    tasks:
      - [add, "E:フライパン", "A:サラダ油", "S:薄く"]   # 油をひく is add; 薄く is its degree (as in puripuri-6)
      - [heat, "C:low"]
      - [transfer, "F:@3", "T:お玉"]         # 半量ずつ, 2か所: quantities
      - [add, "E:フライパン", "A:水"]        # あいたところ only locates
      - [cover]
      - [bake, "S:6分"]
    dropped: [not-procedure]
  - n: 5
    tasks:
      - [cover]                              # lid off
      - [flip, "T:フライ返し", "S:そっと"]
      - [cover]                              # 再び is a sequence word
      - [bake, "C:low", "S:5分"]
    dropped: [not-procedure]                 # doneness check (as puripuri-6 step 4)
  - n: 6
    tasks:
      - [transfer, "U:器"]
      - [transfer, "A:バター"]
      - [pour, "A:メープルシロップ"]         # a syrup is A (section 1)
    dropped: [conditional, comment]          # the only action is optional (好みで); credit line (rule 16)
