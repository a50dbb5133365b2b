# Gold for k07-nikusui.html (webstyle12, writer k: a 関西弁 food blogger's old blog; written and annotated blind from the
# spec; CC0-1.0). schema.org microdata only (no JSON-LD): recipeIngredient <li>s with name and amount <span>s;
# recipeInstructions an ItemList of HowToStep items whose itemprop="text" is the step.
id: k07-nikusui
recipe: k07-nikusui.html
steps:
  - n: 1
    tasks:
      - [cut, "F:豆腐|豆腐（絹）"]    # 食べやすい大きさに: a size
      - [cut, "F:青ねぎ"]             # 小口切りにしといて
  - n: 2
    tasks:
      - [add, "E:鍋", "A:だし"]
      - [heat, "C:medium"]
      - [boil]                        # ? 沸いてきたら: わく as the intransitive of 沸かす (rule 14, webstyle11 h03 5)
      - [season, "A:薄口醤油", "A:みりん", "A:塩"]   # 味つけする
    dropped: [comment]                # a tip
  - n: 3
    tasks:
      - [add, "F:牛肉|牛バラ薄切り肉"]   # ? 広げて入れる: one act (k04 3); 1枚ずつ: no code
      - [skim]                        # 色が変わったら: a state; すぐ not S
    dropped: [comment]
  - n: 4
    tasks:
      - [add, "F:豆腐|豆腐（絹）"]
      - [simmer, "C:low", "S:5分", "S:コトコト"]   # 煮たら…しみてくるで: the main clause a result (しみる has no row), the sentence kept
  - n: 5
    tasks:
      - [transfer, "U:椀"]            # 盛る
      - [transfer, "F:青ねぎ"]        # のせる; たっぷり not S; 出来上がり in the same sentence
    dropped: [conditional]            # 七味はお好みで
  - n: 6
    excluded: comment
