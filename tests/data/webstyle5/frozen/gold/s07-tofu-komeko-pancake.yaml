# Gold for s07-tofu-komeko-pancake.txt (webstyle5, writer s: co-op page; written and annotated blind from the spec;
# CC0-1.0). Each line is a step.
id: s07-tofu-komeko-pancake
recipe: s07-tofu-komeko-pancake.txt
steps:
  - n: 1
    tasks:
      - [add, "U:ボウル|ボール", "F:豆腐|絹ごし豆腐"]
      - [mix, "T:泡立て器", "S:よく"]   # until-smooth clause: state
  - n: 2
    tasks:
      - [add, "A:砂糖", "F:豆乳|無調整豆乳"]   # soy milk is F, like milk (section 1)
      - [mix]                      # さらに: sequence
      - [mix, "F:米粉", "F:ベーキングパウダー"]   # ? 合わせる is mix (section 3); baking powder typed F with the flours (NOTES 14)
      - [add]                      # ? ふるい入れる: the sift verb has no operation, so 入れる decides (NOTES 10)
      - [mix, "T:ゴムベラ|ヘラ", "S:さっくりと|さっくり"]
  - n: 3
    tasks:
      - [heat, "E:ホットプレート", "S:160℃"]   # 温める
      - [spread, "T:キッチンペーパー", "A:サラダ油", "S:薄く"]   # 塗る; paper used to spread oil is T
  - n: 4
    tasks:
      - [pour, "F:@2|生地", "T:お玉"]   # 流す; 丸く is a shape
      # holes-appear clause: state
      - [flip]
  - n: 5
    tasks:
      - [cover]
      - [bake, "C:low", "S:2分"]   # the bracketed aside gives no codes (rule 1)
      - [heat]                     # ? 火を通す is listed under heat (section 3): a second operation, not a restatement of the bake
      - [bake, "F:生地"]           # ? the rest of the batter, baked the same way: one bake (NOTES 12)
  - n: 6
    tasks:
      - [transfer, "U:器"]
      - [serve, "F:いちご"]
      - [pour, "A:メープルシロップ"]
