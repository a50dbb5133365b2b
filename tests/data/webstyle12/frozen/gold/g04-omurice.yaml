# Gold for g04-omurice.txt (webstyle12, writer g: an AI chatbot's answer pasted by a user; written and annotated blind
# from the spec; CC0-1.0). Recipe data, one step a line opened by a keycap emoji number (1️⃣ … 9️⃣, 🔟); groups
# 【チキンライス】 and 【卵】, the second ended by a blank line.
id: g04-omurice
recipe: g04-omurice.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:鶏もも肉"]           # 1.5cm角: a size
      - [cut, "F:玉ねぎ"]             # みじん切りにする
  - n: 2
    tasks:
      - [dissolve, "E:フライパン", "A:バター", "C:medium"]   # 溶かす; 10g: a quantity
      - [stir_fry, "F:鶏肉|鶏もも肉"]
      - [add, "F:玉ねぎ"]             # 色が変わったら: a state
      - [stir_fry]                    # 透き通るまで: a state; 〜しましょう: the step's instruction
  - n: 3
    tasks:
      - [add, "A:ケチャップ"]
      - [stir_fry, "S:30秒"]          # the **bold** marks give no codes
      - [boil]                        # ? 水分を飛ばす read as the listed 飛ばす (boil)
    dropped: [comment]                # 💡
  - n: 4
    tasks:
      - [add, "F:ご飯"]
      - [stir_fry, "S:よく"]          # 炒め合わせる
      - [season, "A:塩・こしょう"]    # 味を調える; one code (webstyle11)
      - [transfer, "U:器"]            # 盛る
      - [shape]                       # 形を整えておく
  - n: 5
    tasks:
      - [crack, "U:ボウル", "F:卵"]   # 割り入れる (rule 4)
      - [add, "F:牛乳"]
      - [mix, "T:菜箸"]               # 溶きほぐす
    dropped: [comment]                # ? a bracketed tip after the 。, its own sentence (webstyle11 NOTES 8)
  - n: 6
    tasks:
      - [wipe, "E:フライパン", "T:キッチンペーパー", "S:さっと"]
      - [add, "A:バター"]             # 残りの: a quantity
      - [heat, "C:medium"]
  - n: 7
    tasks:
      - [dissolve, "A:バター"]        # バターが溶けたら (rule 14)
      - [pour, "F:卵液", "S:一気に"]  # 流し入れる
      - [mix, "T:菜箸", "S:大きく", "S:5〜6回"]   # ? 大きく as S (manner of the stir); かき混ぜる
  - n: 8
    tasks:
      - [heat_off]                    # 半熟状になったら: a state
      - [transfer, "F:@4|チキンライス"]   # のせる; 4のチキンライスの上に: a referenced food as destination (rules 5, 10); すべらせる has no row
  - n: 9
    tasks:
      - [pour, "A:ケチャップ|ケチャップ（仕上げ用）"]   # かける; 完成です in the same sentence
  - n: 10
    excluded: comment                 # ? a ※ safety note (rule 8); 〜方は would make it conditional as well
