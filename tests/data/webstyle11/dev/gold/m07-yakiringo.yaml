# Gold for m07-yakiringo.json (webstyle11, writer m: a meal-kit (dessert kit) card; written and annotated blind from
# the spec; CC0-1.0). JSON-LD, HowToSteps with `text` only; packets named in brackets; oven baking.
id: m07-yakiringo
recipe: m07-yakiringo.json
steps:
  - n: 1
    tasks:
      - [heat, "E:オーブン", "C:preheat", "S:200℃"]   # ? 予熱する read like 弱火にする (webstyle10 NOTES 19)
      - [transfer, "U:天板", "U:クッキングシート"]   # 敷く (a sheet that lines: U)
  - n: 2
    tasks:
      - [wash, "F:りんご|りんご（紅玉）", "S:よく"]
      - [cut]                         # 8等分のくし形に: a shape, not S; 皮つきのまま: no row
      - [trim]                        # 芯を取り除く
  - n: 3
    tasks:
      - [add, "U:ボウル", "F:りんご"]
      - [sprinkle, "A:グラニュー糖|グラニュー糖（黄袋）", "A:シナモン|シナモン（小袋）"]   # the brackets give no codes
  - n: 4
    tasks:
      - [add, "U:ボウル", "F:クランブルミックス|クランブルミックス（白袋）", "A:バター"]   # ? 室温に戻した: 戻す in another sense (not a transfer), no task
      - [mix]                         # ? すり合わせる: the first verb has no row, the compound read by 合わせる; そぼろ状にする has no row
  - n: 5
    tasks:
      - [transfer, "U:耐熱皿", "F:りんご"]   # 並べる
      - [sprinkle, "F:@4|クランブル"]   # 散らす; rule 10
  - n: 6
    tasks:
      - [transfer, "U:天板"]          # のせる
      - [bake, "E:オーブン", "S:200℃", "S:20分"]
  - n: 7
    excluded: conditional             # 〜場合は、さらに…焼いてください
  - n: 8
    tasks:
      - [rest]                        # ? 粗熱が取れたら (rule 3) before a non-cooking main verb (召し上がる)
    dropped: [comment]                # a suggestion (〜のもおすすめです)
