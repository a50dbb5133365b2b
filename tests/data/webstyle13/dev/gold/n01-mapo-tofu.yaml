# Gold for n01-mapo-tofu.txt (webstyle13, writer n: email newsletters and voice-assistant readouts; written and
# annotated blind from the spec; CC0-1.0). Recipe data, steps `(1)`; the mail's header is the description; the three
# footer lines after (8) have no number and are steps 9-11 (webstyle12 NOTES 3); groups 【合わせ調味料】, 【水溶き片栗粉】.
id: n01-mapo-tofu
recipe: n01-mapo-tofu.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:豆腐|木綿豆腐"]      # 2cm角: a size
      - [add, "A:塩", "A:熱湯"]       # 塩少々を加えた熱湯 (rule 12): the relative clause's task
      - [parboil, "A:熱湯", "S:2分"]  # ゆでて
      - [drain, "U:ザル"]             # ザルにあげる
    dropped: [comment]
  - n: 2
    tasks:
      - [cut, "F:長ねぎ", "F:にんにく", "F:生姜"]   # ? one clause with a list of three foods: one task
  - n: 3
    tasks:
      - [mix, "A:水", "A:鶏ガラスープの素", "A:醤油", "A:甜麺醤", "A:砂糖"]   # 合わせ調味料の材料: the group's members
  - n: 4
    tasks:
      - [heat, "E:フライパン", "A:ごま油"]   # 油を熱する
      - [add, "F:ひき肉|豚ひき肉"]
      - [mix]                         # ほぐしながら (rule 2)
      - [stir_fry, "C:medium"]        # ? 中火で inside the ながら clause, coded on the main verb
  - n: 5
    tasks:
      - [add, "A:豆板醤", "F:にんにく", "F:生姜"]   # 肉の色が変わったら: a state
      - [stir_fry]                    # 香りが出るまで: a state
  - n: 6
    tasks:
      - [add, "F:@3"]
      - [boil]                        # 煮立てる
      - [add, "F:豆腐|木綿豆腐"]
      - [simmer, "C:low", "S:3分"]
  - n: 7
    tasks:
      - [heat_off]                    # いったん: not S
      - [pour, "F:片栗粉", "A:水"]    # ? 水溶き片栗粉: the group's name stands for its members (section 2, webstyle12 NOTES 4)
      - [heat]                        # 火にかける; 再び: not S
      - [boil, "S:1分"]               # 煮立てる; とろみがつくまで: a state
  - n: 8
    tasks:
      - [add, "F:長ねぎ"]
      - [mix]                         # ? ひと混ぜする (webstyle12 NOTES 12)
      - [transfer, "U:器"]
  - n: 9
    excluded: comment                 # next week's menu
  - n: 10
    excluded: reference               # a pointer to other recipes with a link (rule 16)
  - n: 11
    excluded: comment                 # ? an unsubscribe link: an editorial line, not a recipe pointer (rule 16)
