# Gold for n06-dutch-baby.txt (webstyle5, writer n: food blogger; written and annotated blind from the spec; CC0-1.0).
# Steps are blocks separated by blank lines; each line of a block ends a sentence.
id: n06-dutch-baby
recipe: n06-dutch-baby.txt
steps:
  - n: 1
    tasks:
      - [heat, "E:オーブン", "S:220℃"]   # 予熱する is heat; no C when the verb is the preheat itself (NOTES 16)
      - [add, "E:フライパン", "E:オーブン"]   # ? the pan is the object, the oven the destination: both E
      - [heat]                     # 温める
    dropped: [comment]
  - n: 2
    tasks:
      - [crack, "U:ボウル|ボール", "F:卵"]
      - [mix, "T:泡立て器", "S:よく"]   # 溶きほぐす is mix
      - [add, "A:砂糖", "A:塩"]
      - [mix]
      - [add, "F:薄力粉"]          # ? ふるい入れる: the sift verb has no operation, so 入れる decides (NOTES 10)
      - [mix]                      # temporal clause with an operation verb after another operation (the add) is a task (rules 3, 13)
      - [add, "F:牛乳", "S:3回"]   # N回に分けて gives N回 (NOTES 13)
      - [mix]                      # そのつど: no code; until-smooth clause: state
    dropped: [comment]             # 〜とよいでしょう (rule 8)
  - n: 3
    tasks:
      - [transfer, "T:ミトン", "E:オーブン", "E:フライパン"]   # ? the mitt (ミトンをする is no operation) attaches to the next task (rule 5) and is typed T; 熱くなった is no 熱した
      - [add, "A:バター"]
      - [dissolve]
      # butter-melted clause restates the dissolve just instructed (rule 13)
      - [pour, "F:生地", "S:一気に"]   # すぐに: sequence word
  - n: 4
    tasks:
      - [transfer, "E:フライパン", "E:オーブン"]   # 戻す
      - [bake, "S:220℃", "S:15〜18分"]
    dropped: [comment]             # a warning; 焼き上がるまで sits in a no-open instruction with no operation
  - n: 5
    tasks:
      # the puffed-up-and-browned clause is a state clause; こんがりと inside it is not coded (rule 11)
      - [transfer]                 # 取り出す
      - [cut, "F:バナナ"]
      - [transfer]                 # のせる; the topping's destination is omitted, not filled in
      - [pour, "A:メープルシロップ"]   # a syrup is A (section 1)
      - [sprinkle, "A:粉砂糖"]     # ? powdered sugar typed A as a sugar; the optional clause is kept (rule 8)
    dropped: [comment]
