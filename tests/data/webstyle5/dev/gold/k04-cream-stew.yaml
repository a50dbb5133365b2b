# Gold for k04-cream-stew.txt (webstyle5, writer k: video-recipe / curation site; written and annotated blind from
# the spec; CC0-1.0). Steps are blocks separated by blank lines; each line of a block ends a sentence.
id: k04-cream-stew
recipe: k04-cream-stew.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:玉ねぎ"]          # parallel construction (rule 4)
      - [cut, "F:にんじん"]
      - [cut, "F:しめじ"]          # 切り落とす: the first verb (rule 4); 石づき not coded
      - [mix]                      # ほぐす is mix; the topic is coded on the first task of its chain (NOTES 11)
      - [cut, "F:ブロッコリー"]    # 小房に分ける is cut
  - n: 2
    tasks:
      - [peel, "F:じゃがいも"]
      - [cut]
      - [add, "U:耐熱ボウル|ボウル|ボール"]
      - [cover, "U:ラップ", "S:ふんわりと|ふんわり"]
      - [microwave, "E:電子レンジ", "S:4分"]   # the bracketed power gives no code (rules 1, 7)
  - n: 3
    tasks:
      - [cut, "F:鶏もも肉|鶏肉"]
      - [sprinkle, "A:塩こしょう"]
  - n: 4
    tasks:
      - [add, "E:鍋", "A:バター"]
      - [dissolve, "C:medium"]     # 溶かす
      - [bake, "F:鶏もも肉|鶏肉"]  # 皮目から only locates
      # browned clause restates the bake (rule 2a)
      - [add, "F:玉ねぎ", "F:にんじん", "F:しめじ"]
      - [stir_fry]                 # until-softened clause: state
  - n: 5
    tasks:
      - [heat, "C:low"]
      - [sprinkle, "F:薄力粉"]     # ふり入れる is sprinkle (rule 4)
      - [stir_fry, "S:1分"]        # until-no-raw-flour clause: state
    dropped: [comment]             # ポイント line
  - n: 6
    tasks:
      - [add, "A:水", "A:コンソメ顆粒|コンソメ", "A:ローリエ"]   # group （A）; a dried herb is A (section 1)
      - [mix]
      - [boil]
      - [add, "F:@2|じゃがいも"]
      - [cover]                    # 蓋 is no code
      - [simmer, "C:low", "S:10分"]
  - n: 7
    tasks:
      - [add, "F:ブロッコリー"]
      - [add, "F:牛乳", "F:生クリーム", "S:少しずつ"]   # group （B）
      - [mix]                      # 〜ながら gives its own task (rule 2)
      - [simmer, "S:5分"]          # temporal clause after another operation (the mix) is a task (rules 3, 13)
      - [season, "A:塩"]
    dropped: [comment, comment]    # ポイント line: advice (〜しましょう) and its reason
  - n: 8
    tasks:
      - [transfer, "U:器"]
      - [sprinkle, "A:粗びき黒こしょう|黒こしょう|こしょう", "A:乾燥パセリ|パセリ"]   # ? optional clause kept (rule 8); dried parsley typed A as a dried herb (section 1)
    dropped: [comment]             # credit line (rule 16)
