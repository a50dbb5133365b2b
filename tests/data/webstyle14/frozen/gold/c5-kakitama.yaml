# Gold for c5-kakitama.txt (webstyle14, writer c: a retired 町中華 cook; written and annotated blind from the spec;
# CC0-1.0). Recipe data, steps ①…⑥; group 【水溶き片栗粉】 named by its name in step 3.
id: c5-kakitama
recipe: c5-kakitama.txt
steps:
  - n: 1
    tasks:
      - [trim, "F:しいたけ"]          # 石づきを取って
      - [cut]                         # 薄切り (the topic coded once, NOTES 13)
      - [cut, "F:長ねぎ"]             # 斜め薄切りにする (parallel, rule 4)
      - [mix, "U:ボウル", "F:卵"]     # 溶きほぐす
  - n: 2
    tasks:
      - [add, "E:鍋", "A:水", "A:鶏ガラスープの素"]
      - [heat, "C:medium"]            # 火にかける
      - [boil]                        # ? 沸いたら: the intransitive of 沸かす, a temporal clause of a listed operation (rules 3, 14)
      - [add, "F:しいたけ"]
      - [simmer, "S:2分"]
  - n: 3
    tasks:
      - [season, "A:醤油", "A:塩こしょう"]   # 味を調える
      - [pour, "F:片栗粉", "A:水"]    # ? 水溶き片栗粉: the group's name stands for its members (webstyle13 NOTES 4); とろみをつける: no row
  - n: 4
    tasks:
      - [boil]                        # 煮立ったら (rule 3); 再び: not S
      - [pour, "F:溶き卵|卵", "S:細く"]   # ? 細く of a pour: the manner of the stream, read as S (not the shape of a cut)
  - n: 5
    tasks:
      - [heat_off]                    # 卵がふわっと浮いてきたら: a state (浮く has no row)
      - [pour, "A:ごま油"]            # ? たらす: no row, a synonym of 回しかける / 注ぐ (rule 15)
  - n: 6
    tasks:
      - [transfer, "U:器"]
      - [transfer, "F:長ねぎ"]        # のせる
    dropped: [comment, comment]       # advice and its reason (a negated instruction, 触らないこと)
