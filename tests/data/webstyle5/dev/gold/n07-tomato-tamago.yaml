# Gold for n07-tomato-tamago.txt (webstyle5, writer n: food blogger; written and annotated blind from the spec; CC0-1.0).
# Steps are blocks separated by blank lines; each line of a block ends a sentence.
id: n07-tomato-tamago
recipe: n07-tomato-tamago.txt
steps:
  - n: 1
    tasks:
      - [trim, "F:トマト"]         # ヘタを取る
      - [cut]                      # 8等分のくし形切り
      - [cut, "F:長ねぎ"]
  - n: 2
    tasks:
      - [crack, "U:ボウル|ボール", "F:卵"]   # 割りほぐす: first verb (rule 4)
      - [add, "A:鶏ガラスープの素", "A:砂糖", "A:塩", "A:水"]   # group 【A】; 半量 is a quantity; the aside gives nothing
      - [mix]
  - n: 3
    tasks:
      - [heat, "E:フライパン", "A:サラダ油", "C:high", "S:しっかり"]   # 大さじ1 is a quantity
      - [pour, "F:@2|卵液", "S:一気に"]
      - [mix, "S:大きく"]          # ? big strokes on a mix (NOTES 13)
      # half-set clause: state
      - [transfer, "U:ボウル|ボール"]   # すぐに: sequence word
    dropped: [comment]             # 〜のがコツです, with a reason clause
  - n: 4
    tasks:
      - [add, "E:フライパン", "A:サラダ油"]   # 残り, 同じ: no codes
      - [heat, "C:medium"]
      - [stir_fry, "F:長ねぎ"]
      # aroma clause: state
      - [add, "F:トマト"]
      - [stir_fry, "S:1分"]        # until-the-skin-curls clause: state
    dropped: [conditional]         # 〜ようなら…短めにしてください
  - n: 5
    tasks:
      - [add, "A:鶏ガラスープの素", "A:砂糖", "A:塩", "A:水"]   # 残りの【A】: the group still expands (NOTES 15)
      - [mix, "S:さっと"]
      - [transfer, "F:卵"]         # ? relative clause 取り出しておいた卵 recalls step 3 and still gives its task (rule 12, as puripuri-3 step 5)
      - [add, "F:卵"]              # 戻し入れる is add
      # the not-break-it purpose clause (くずさない) has no operation; 返すように is a manner simile, not a flip (NOTES 9)
      - [mix, "T:ヘラ", "S:2〜3回"]   # 底から only locates
      - [heat_off]
  - n: 6
    tasks:
      - [transfer, "U:器"]         # 盛りつけて完成です: kept whole
    dropped: [comment]
