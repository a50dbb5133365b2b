# Gold for k03-lettuce-fried-rice.html (webstyle5, writer k: video-recipe / curation site; written and annotated blind
# from the spec; CC0-1.0). An HTML page with a schema.org Recipe in JSON-LD whose recipeInstructions are HowToSections:
# every HowToStep is one step, numbered 1…N across the sections in order; section names are not sentences (NOTES 1).
# The page body outside the JSON-LD (video link, コツ・ポイント, credit) is not annotated.
id: k03-lettuce-fried-rice
recipe: k03-lettuce-fried-rice.html
steps:
  - n: 1
    tasks:
      - [mix, "F:カニカマ"]        # ほぐす (shred apart) is listed under mix; the hand is no tool code
      - [cut, "F:レタス"]          # ちぎる is cut
      - [cut, "F:長ねぎ"]
  - n: 2
    tasks:
      - [crack, "U:ボウル|ボール", "F:卵"]   # 割りほぐす: the first verb decides (rule 4)
      - [add, "F:ご飯"]            # 温かい is no code
      - [mix, "S:よく"]
  - n: 3
    tasks:
      - [add, "E:フライパン", "A:サラダ油"]
      - [heat, "C:high"]
      - [stir_fry, "F:長ねぎ"]
  - n: 4
    tasks:
      # aroma clause: state (rule 2b)
      - [add, "F:@2"]              # ② is step 2 of the page's running numbering
      - [mix, "T:ヘラ"]            # ? 切るように (as if cutting) is a manner simile, not a cut: no task (NOTES 9)
      - [stir_fry, "S:2分"]
  - n: 5
    tasks:
      # becomes-fluffy clause (〜になる): state
      - [add, "F:カニカマ", "A:鶏ガラスープの素", "A:塩こしょう"]
      - [stir_fry]
  - n: 6
    tasks:
      - [add, "F:レタス"]
      - [stir_fry, "S:さっと"]
      - [pour, "A:しょうゆ"]       # 鍋肌 only locates (NOTES 11)
      - [add, "A:ごま油"]          # 仕上げに: sequence, no code
      - [mix]                      # ひと混ぜする is mix
      - [heat_off]
  - n: 7
    tasks:
      - [transfer, "U:器"]         # a sentence ending …たら完成です with an action is kept whole
