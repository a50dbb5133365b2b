# Gold for m03-mabo.txt (webstyle11, writer m: a meal-kit instruction card; written and annotated blind from the spec;
# CC0-1.0). Groups as leading letters (`A 麻婆だれ（赤袋）`, `B とろみ粉（白袋）`) named 「Aの袋」「Bの袋」.
id: m03-mabo
recipe: m03-mabo.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:豆腐|絹ごし豆腐"]
      - [add, "U:耐熱容器"]
      - [microwave, "E:電子レンジ", "S:2分"]   # ラップをせずに: no task, no code; (600W) not S
      - [drain, "S:しっかり"]         # 出てきた水: not coded (rule 6); 出てくる has no row
    dropped: [not-procedure]          # 【豆腐の下ごしらえ】
  - n: 2
    tasks:
      - [heat, "E:フライパン", "A:ごま油"]
      - [add, "F:ひき肉|豚ひき肉"]
      - [mix]                         # ほぐしながら (rule 2)
      - [stir_fry, "C:medium"]        # ? 中火で stands before ほぐしながら but qualifies the frying
    dropped: [not-procedure]          # 【ひき肉を炒める】
  - n: 3
    tasks:
      - [add, "A:麻婆だれ（赤袋）|麻婆だれ|赤袋", "A:水"]   # ? Aの袋: the group A (one member, a bought sauce typed A)
      - [mix]
      - [boil]                        # 煮立たせる; 肉の色が変わったら: a state
  - n: 4
    tasks:
      - [add, "F:@1|豆腐"]            # rule 10
      - [mix, "T:木べら", "S:やさしく"]   # ? くずさないように: a negated purpose, no task; やさしく an adverb of manner (S)
      - [simmer, "C:low", "S:3分"]
  - n: 5
    tasks:
      - [heat_off]                    # いったん: not S
      - [mix, "F:とろみ粉（白袋）|とろみ粉|白袋", "A:水"]   # 溶く; ? Bの袋: group B (a starch: F); (分量外) no codes
      - [pour]                        # 回し入れる
    dropped: [not-procedure]          # 【とろみをつける】
  - n: 6
    tasks:
      - [heat, "C:medium"]            # 中火にかける; 再び not S
      - [mix]                         # 混ぜながら
      - [boil, "S:1分", "S:しっかり"]
    dropped: [comment]                # a reason (〜ないと…残ります)
  - n: 7
    tasks:
      - [sprinkle, "F:長ねぎ"]
      - [transfer, "U:器"]
    dropped: [conditional]            # 辛いのがお好きな方は…
