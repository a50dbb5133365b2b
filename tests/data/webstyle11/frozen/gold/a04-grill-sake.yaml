# Gold for a04-grill-sake.json (webstyle11, writer a: a gas-appliance maker's recipe page for a grill in the hob;
# written and annotated blind from the spec; CC0-1.0). JSON-LD, a list of plain strings; group letters `A みそ`.
id: a04-grill-sake
recipe: a04-grill-sake.json
steps:
  - n: 1
    tasks:
      - [sprinkle, "F:鮭|生鮭（切り身）", "A:酒"]   # 両面に: no code
      - [rest, "S:10分"]              # おく with a duration
      - [wipe, "T:キッチンペーパー"]  # 水気 not coded (rule 6)
  - n: 2
    tasks:
      - [mix, "A:みそ", "A:みりん", "A:砂糖"]   # A; みそ床を作る has no row
      - [spread, "F:鮭"]              # 塗る; 鮭の両面に: a food as destination (rule 5)
      - [wrap, "U:ラップ"]            # 包む; the sheet that wraps (U)
      - [marinate, "E:冷蔵庫", "S:1時間以上|1時間"]
  - n: 3
    tasks:
      - [add, "E:グリル", "U:受け皿", "A:水"]   # ? 受け皿 (the grill's drip tray) typed U, グリルの a noun in the phrase coded E
      - [transfer, "U:焼き網|網", "U:アルミホイル"]   # ? 敷く (a lining sheet, U); 焼き網 typed U; the bracket gives no codes
  - n: 4
    tasks:
      - [wipe, "S:軽く"]              # ? ぬぐい取る (rule 4, 拭う as 拭く by rule 15); the みそ removed not coded (rule 6 by analogy)
      - [transfer, "U:焼き網|網"]     # 並べる; 皮目を上にして: no row
  - n: 5
    tasks:
      - [add, "E:グリル"]             # ? 入れる of the rack into the grill
      - [bake, "C:medium", "S:8〜10分"]
    dropped: [comment]                # a reason and a check (様子を見る has no row)
  - n: 6
    excluded: conditional             # 〜場合は…追加
  - n: 7
    tasks:
      - [transfer, "U:器"]
      - [serve, "F:大根おろし"]
  - n: 8
    excluded: no-cooking              # ? cleaning the appliance after use (洗う of the drip tray, not of a food)
