# Gold for s05-honey-lemon-ginger.json (webstyle7, writer s: supermarket / food-brand / cooperative recipe cards;
# written and annotated blind from the spec; CC0-1.0). JSON-LD, HowToSteps with name and text (the name is not a
# sentence; NOTES); a drink; step 5's 「3を」 is written as the number says (rule 10).
id: s05-honey-lemon-ginger
recipe: s05-honey-lemon-ginger.json
steps:
  - n: 1
    tasks:
      - [wash, "F:レモン|国産レモン", "S:よく"]
      # こする has no row; its 塩 (a food-like code) is not carried (rule 2b)
      - [wash, "A:水"]              # ? 水で流す (rinse) read as 洗い流す (NOTES 9a), not pour
      - [cut]                       # 3mm厚さの輪切り
  - n: 2
    tasks:
      - [cut, "F:しょうが"]         # 皮ごと: no code
  - n: 3
    tasks:
      # ? 煮沸消毒した (sterilised earlier): no row, no task
      - [transfer, "U:保存瓶", "F:レモン", "F:しょうが"]   # ? 重ねる; the destination is coded on the first task of the て-chain
      - [add]                       # 入れる; 交互に: no code
  - n: 4
    tasks:
      - [pour, "A:はちみつ|ハチミツ本舗 純粋はちみつ|純粋はちみつ"]   # honey is A (section 1); 全体がかぶるまで: a state
      - [cover]
      - [rest, "E:冷蔵庫", "S:1日以上|1日"]
    dropped: [comment]              # ? a ※ note worded as an instruction (rule 8); ゆする has no row
  - n: 5
    tasks:
      - [add, "U:マグカップ", "F:@3", "F:レモン"]   # 3を (rule 10: as the number says); 大さじ2, 1枚: quantities
      - [pour, "A:熱湯|湯"]         # 150ml: quantity
      - [mix, "S:よく"]
  - n: 6
    excluded: comment               # 〜と…楽しめます: a serving suggestion; 割る in another sense, hypothetical
