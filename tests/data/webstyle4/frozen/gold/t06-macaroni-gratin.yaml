# Gold for t06-macaroni-gratin.txt (webstyle4, writer t: terse; written and annotated blind from the spec; CC0-1.0).
id: t06-macaroni-gratin
recipe: t06-macaroni-gratin.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:鶏肉|鶏もも肉"]
      - [sprinkle, "A:塩", "A:こしょう"]
      - [cut, "F:玉ねぎ"]          # elided verb, parallel construction (rule 4)
      - [cut, "F:マッシュルーム"]
      - [cut, "F:ブロッコリー"]    # 小房に分ける is cut
  - n: 2
    tasks:
      - [boil, "E:鍋", "A:湯"]
      - [add, "A:塩"]              # the bracketed aside gives no codes
      - [parboil, "F:ブロッコリー", "S:1分"]
      - [transfer]                 # take out
      - [parboil, "A:湯", "F:マカロニ"]   # 同じ is no code
      - [drain, "U:ザル"]
  - n: 3
    tasks:
      - [dissolve, "E:フライパン", "A:バター", "C:medium"]   # 10g is a quantity in a step
      - [stir_fry, "F:鶏肉|鶏もも肉", "F:玉ねぎ"]
      # colour-change clause: state
      - [add, "F:マッシュルーム"]
      - [stir_fry, "S:さっと"]
  - n: 4
    tasks:
      - [add, "A:バター"]          # 残り is a quantity
      - [dissolve]
      - [sprinkle, "F:薄力粉"]     # sprinkle-in compound (rule 4)
      - [stir_fry, "C:low", "S:2分"]
  - n: 5
    tasks:
      - [add, "F:牛乳", "S:3回"]   # 3回に分けて: a count
      - [mix]                      # ? そのつど (each time) read as a sequence word, not S (NOTES 13); the make-smooth verb is no operation
      - [add, "A:コンソメ", "A:ナツメグ"]
      - [simmer, "S:5分"]          # the until-thick clause is a state clause
  - n: 6
    tasks:
      - [add, "F:@2"]
      - [mix]
      - [season, "A:塩", "A:こしょう"]
  - n: 7
    tasks:
      - [heat, "E:オーブン", "S:220℃"]   # the preheat verb is the operation itself: no C code (as puripuri-6)
  - n: 8
    tasks:
      - [spread, "U:耐熱皿|皿", "A:バター"]
      - [add, "F:@6"]              # 半量 is a quantity (NOTES 12)
      - [sprinkle, "F:チーズ|ピザ用チーズ"]
      - [transfer, "F:@6"]         # the layer-on verb 重ねる is transfer
      - [sprinkle, "F:チーズ|ピザ用チーズ", "F:パン粉"]
      - [cut, "A:バター"]          # ちぎる is cut
      - [transfer]
  - n: 9
    tasks:
      - [bake, "E:オーブン", "C:preheat", "S:15分"]   # ? 予熱した before the oven read like 熱した before a cookware noun (rule 5, NOTES 17); the browned clause restates the bake
    dropped: [conditional]   # ※ alternative with 〜場合は
  - n: 10
    tasks:
      - [transfer]
      - [rest, "S:5分"]
