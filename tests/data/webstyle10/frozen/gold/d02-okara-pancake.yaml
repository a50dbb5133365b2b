# Gold for d02-okara-pancake.json (webstyle10, writer d: a low-carb blog; written and annotated blind from the spec;
# CC0-1.0). JSON-LD, recipeInstructions a list of plain strings, each one step.
id: d02-okara-pancake
recipe: d02-okara-pancake.json
steps:
  - n: 1
    excluded: comment                 # 【ポイント】 a note label; a substitution remark with no action
  - n: 2
    tasks:
      - [crack, "U:ボウル", "F:卵"]   # 割り入れる
      - [add, "A:ラカント"]
      - [mix, "T:泡立て器", "S:しっかり"]
  - n: 3
    tasks:
      - [add, "F:豆乳|無調整豆乳", "F:ヨーグルト|ギリシャヨーグルト"]   # 豆乳 typed F like milk
      - [mix]
  - n: 4
    tasks:
      - [add, "F:おからパウダー", "F:ベーキングパウダー"]   # ? ベーキングパウダー typed F (webstyle9 NOTES 16)
      - [mix]                         # ダマがなくなるまで: a state
      - [rest, "S:5分"]
    dropped: [comment]                # a reason and a warning (省略しないで: negated)
  - n: 5
    tasks:
      - [heat, "E:フライパン", "C:medium"]   # 弱めの中火
      - [spread, "A:ココナッツオイル", "T:キッチンペーパー"]   # 塗る; 薄く: not S
  - n: 6
    tasks:
      - [pour, "E:フライパン", "C:heated", "F:生地", "T:お玉"]   # 熱した before the pan: C:heated on the task that uses it (rule 5); 1/4量: a quantity
  - n: 7
    tasks:
      - [cover]
      - [bake, "C:low", "S:3分"]
      - [flip]                        # 穴があいたら: a state
  - n: 8
    tasks:
      - [bake, "S:2分"]
      - [transfer, "U:皿"]            # 取り出す
      - [bake]                        # ? 残りも同様に焼く: an instruction for the remaining batter; 同様に: not S
  - n: 9
    dropped: [comment, conditional]   # a suggestion; 〜場合は…少量に
  - n: 10
    excluded: comment                 # ? a nutrition line
