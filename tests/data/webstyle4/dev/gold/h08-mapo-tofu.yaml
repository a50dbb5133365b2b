# Gold for h08-mapo-tofu.html (webstyle4, writer h: home cook; written and annotated blind from the spec; CC0-1.0).
# An HTML page with a schema.org Recipe in JSON-LD: one step per HowToStep, numbered from 1 in order; ingredient
# groups are the leading marks of recipeIngredient strings (NOTES 1). The page body outside the JSON-LD is not annotated.
id: h08-mapo-tofu
recipe: h08-mapo-tofu.html
steps:
  - n: 1
    tasks:
      - [cut, "F:豆腐|絹ごし豆腐"]
      - [cut, "F:長ねぎ", "F:にんにく", "F:しょうが"]   # one verb over a list: one task
  - n: 2
    tasks:
      - [boil, "E:鍋", "A:お湯|湯"]
      - [add, "A:塩"]                # 少々 and the bracketed aside are not coded
      - [add, "F:豆腐|絹ごし豆腐"]
      - [parboil, "S:2分"]           # temporal clause with an operation verb is a task (rule 3)
      - [drain, "U:ザル"]
    dropped: [comment]
  - n: 3
    tasks:
      - [mix, "A:水", "A:鶏ガラスープの素", "A:しょうゆ", "A:酒", "A:砂糖"]   # group ★
      - [mix, "U:器", "F:片栗粉", "A:水"]   # group ●; the dissolve-in-water verb 溶く is mix
  - n: 4
    tasks:
      - [heat, "E:フライパン", "A:サラダ油"]
      - [stir_fry, "F:にんにく", "F:しょうが", "C:low"]
      # aroma clause: state
      - [add, "F:ひき肉|豚ひき肉"]
      - [heat, "C:medium"]
      - [stir_fry, "S:しっかり"]     # the crumbly-until clause is a state clause
  - n: 5
    tasks:
      - [add, "A:豆板醤", "A:甜麺醤"]
      - [stir_fry]
      - [add, "A:水", "A:鶏ガラスープの素", "A:しょうゆ", "A:酒", "A:砂糖"]
      - [boil]
  - n: 6
    tasks:
      - [add, "F:豆腐|絹ごし豆腐", "S:そっと"]
      - [simmer, "C:medium", "S:3分"]   # slightly-low medium heat is medium
    dropped: [comment]
  - n: 7
    tasks:
      - [add, "F:長ねぎ"]
      - [heat_off]                   # いったん is a sequence word
      - [mix, "F:片栗粉", "A:水", "S:よく"]   # ? もう一度 read as a sequence word, not a count (NOTES 13)
      - [pour]                       # the group is coded once, on the mix (NOTES 11)
  - n: 8
    tasks:
      - [heat]                       # 再び is a sequence word
      # thickened clause: state
      - [boil, "C:high", "S:1分"]
      - [pour, "A:ごま油"]
  - n: 9
    tasks:
      - [transfer, "U:器"]
      - [sprinkle, "A:花椒"]         # optional clause in a sentence with another action: kept; a dried spice is A
    dropped: [comment]               # ? a conditional-looking remark whose verb (増やす) is no operation: comment (NOTES 5)
