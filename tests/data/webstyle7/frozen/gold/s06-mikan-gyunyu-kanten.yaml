# Gold for s06-mikan-gyunyu-kanten.json (webstyle7, writer s: supermarket / food-brand / cooperative recipe cards;
# written and annotated blind from the spec; CC0-1.0). JSON-LD as a top-level list with a BreadcrumbList; three
# HowToSections, steps numbered 1…6 across them; sweets set with agar (寒天).
id: s06-mikan-gyunyu-kanten
recipe: s06-mikan-gyunyu-kanten.json
steps:
  - n: 1
    tasks:
      - [drain, "F:みかん缶"]       # ? 実と汁に分ける read as 汁を切る (rule 15), not cut
      - [transfer, "F:汁"]          # ? 取っておく (set aside into something) read as 取る (transfer); 大さじ3: quantity
    dropped: [comment]              # ? ぬらす has no row: a sentence of verbs outside section 3 (webstyle6 NOTES 5)
  - n: 2
    tasks:
      - [add, "E:鍋", "A:水", "F:さくら印 粉寒天|粉寒天|寒天"]   # ? agar typed F, with the starches and gelatine (webstyle6 NOTES 14)
      - [mix, "S:よく"]
      - [heat, "C:medium"]
  - n: 3
    tasks:
      - [boil]                      # 沸騰したら
      - [heat, "C:low"]
      - [mix]                       # 混ぜながら
      - [simmer, "S:2分"]           # 煮て
      - [simmer, "F:寒天|粉寒天", "S:完全に"]   # ? 煮溶かす: the first verb decides (rule 4); a second task, two verbs of the chain (webstyle6 NOTES 10)
    dropped: [comment]              # ※ note; 固まる is a state verb
  - n: 4
    tasks:
      - [add, "A:砂糖"]
      - [dissolve]                  # 溶かす
      - [heat_off]
      - [heat, "F:牛乳"]            # 人肌に温めた: relative clause (rule 12); 人肌に: no code
      - [add, "F:牛乳", "S:少しずつ"]
      - [mix]
  - n: 5
    tasks:
      - [transfer, "F:みかんの汁|汁"]   # ? 取っておいた: relative clause of step 1's 取る (rule 12), its head coded
      - [add, "F:みかんの汁|汁"]
      - [mix]
      - [transfer, "F:みかん", "U:流し缶"]   # 並べた: relative clause, the head 流し缶 coded on both (rule 12); a mould typed U
      - [pour, "U:流し缶"]          # 流し入れる
  - n: 6
    tasks:
      - [rest]                      # 粗熱が取れたら after another operation (rule 3)
      - [rest, "E:冷蔵庫", "S:2時間以上|2時間"]   # 冷やし固める (webstyle6 NOTES 9)
      - [cut]                       # 切り分ける; 食べやすく: a size
