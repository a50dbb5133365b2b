# Gold for v05-atsuage-miso-itame.txt (webstyle10, writer v: a vegan / allergy-friendly recipe site; written and
# annotated blind from the spec; CC0-1.0). Group 【A】 named by its mark (steps 4 and 7).
id: v05-atsuage-miso-itame
recipe: v05-atsuage-miso-itame.txt
steps:
  - n: 1
    tasks:
      - [pour, "F:厚揚げ", "A:熱湯"]  # かける; 厚揚げ: the topic, on the chain's first task; 油抜きする has no row
      - [wipe, "T:ペーパータオル"]    # 水気をふく (rule 6)
      - [cut]                         # 一口大: a size
  - n: 2
    tasks:
      - [trim, "F:なす"]              # へたを取る
      - [cut]                         # 乱切り
      - [marinate, "A:水", "S:5分"]   # さらす; アクを抜く has no row (webstyle9 NOTES 12)
  - n: 3
    tasks:
      - [trim, "F:ピーマン"]
      - [cut]                         # 乱切り (the verb shared with the next clause)
      - [cut, "F:しょうが"]
  - n: 4
    tasks:
      - [mix, "U:器", "A:みそ", "A:てんさい糖", "A:しょうゆ", "A:昆布だし"]   # 合わせる (listed mix); 小さな: no code
  - n: 5
    tasks:
      - [heat, "E:フライパン", "A:植物油"]   # 大さじ1: a quantity
      - [wipe, "F:なす", "S:よく"]    # ? 拭く; なすの水気: the food whose water is wiped coded F, the water not (rule 6)
      - [add]
      - [stir_fry, "C:medium", "S:3分"]
  - n: 6
    tasks:
      - [transfer]                    # 寄せる; なすがしんなりしたら: a state; 端に: no code
      - [add, "A:油|植物油"]          # たす (足す)
      - [bake, "F:厚揚げ"]
      # ? 全面に焼き色をつけてください: restates the bake just instructed (rules 2a, 13), no task, not excluded
  - n: 7
    tasks:
      - [add, "F:ピーマン", "F:しょうが"]
      - [stir_fry, "S:さっと"]
      - [pour, "A:みそ", "A:てんさい糖", "A:しょうゆ", "A:昆布だし"]   # ? Aを回し入れる: the mark names the group (section 2) though it was mixed in step 4
      - [mix]                         # からめる
  - n: 8
    tasks:
      - [transfer, "U:器"]
    dropped: [comment]                # a serving suggestion (〜にもどうぞ)
