# Gold for r2-satoimo-fukumeni.html (webstyle14, writer r: a 割烹 head chef's kitchen notes; written and annotated blind
# from the spec; CC0-1.0). Microdata only (http://schema.org), and ONE `itemprop="recipeInstructions"` element holding
# the whole method as numbered lines broken by `<br>`: each `N. ` line is step N (NOTES 4). Ingredients in table cells.
id: r2-satoimo-fukumeni
recipe: r2-satoimo-fukumeni.html
steps:
  - n: 1
    tasks:
      - [cut, "F:里芋"]               # 切り落とす (rule 4); 上下を: not coded
      - [peel]                        # ? 六方にむく: a peel; （面取りを兼ねる）: a bracketed aside, no codes (rule 1)
  - n: 2
    tasks:
      - [sprinkle, "A:塩|塩（ぬめり取り用）"]
      - [knead]                       # もむ
      - [wash]                        # 洗い流す (rule 4); ぬめり: what a wash removes, not coded
  - n: 3
    tasks:
      - [add, "E:鍋", "F:里芋", "A:米のとぎ汁"]   # ? rice-washing water read as a water (A); かぶるくらい: a quantity
      - [heat]                        # 火にかける
      - [parboil, "C:medium", "S:10分"]   # 下茹でする; 竹串がすっと通るまで: a state (its adverb not coded, rule 11); 弱めの中火 is medium
  - n: 4
    tasks:
      - [marinate, "A:流水"]          # さらす
      - [drain, "U:ザル"]             # ? ぬめりを落とす: 落とす (into) is add, here another sense (removal): no task
  - n: 5
    tasks:
      - [mix, "E:鍋", "A:だし", "A:薄口醤油", "A:みりん", "A:砂糖", "A:塩"]   # 合わせる; 八方だしとし: no row
      - [add, "F:里芋"]
      - [heat, "C:medium"]            # 中火にかける
  - n: 6
    tasks:
      - [boil]                        # 煮立ったら (rule 3)
      - [heat, "C:low"]               # 弱火にし
      - [cover]                       # ? 紙蓋をする: a paper drop lid, as 落とし蓋をする (the lid not coded)
      - [simmer, "S:15分"]
  - n: 7
    tasks:
      - [heat_off]
      - [rest]                        # 冷まして; 味を含ませる: no row
    dropped: [comment, comment]       # ? 注: a reason, then advice worded as an instruction in a note (rule 8), though 30分置く is a rest
  - n: 8
    tasks:
      - [heat]                        # 温め直す (rule 15); 供する前に: a time phrase
      - [transfer, "U:器"]
      - [pour, "F:煮汁"]              # ? 煮汁を張る: no row, the same sense as 注ぐ (rule 15)
      - [transfer, "F:柚子の皮"]      # ? へぐ (slicing a thin peel) has no row; 天に盛る: transfer
