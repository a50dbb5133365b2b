# Gold for k07-chikuwa-isobeage.txt (webstyle7, writer k: recipe-video site captions; written and annotated blind
# from the spec; CC0-1.0). One step a line; shallow-fried (揚げ焼き); step 7 is wholly conditional.
id: k07-chikuwa-isobeage
recipe: k07-chikuwa-isobeage.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:ちくわ"]           # 斜め半分に: a shape
  - n: 2
    tasks:
      - [add, "U:ボウル|ボール", "F:天ぷら粉", "A:水", "F:青のり"]   # group ●
      - [mix, "T:泡立て器"]         # 衣を作る: 作る has no row, no task (NOTES 9)
  - n: 3
    tasks:
      - [sprinkle, "F:ちくわ", "F:薄力粉|薄力粉（まぶす用）", "S:薄く"]   # ? 薄く on まぶす read as degree (as webstyle6 m04)
      - [marinate, "F:@2|衣"]       # くぐらせる; 2の衣 (rule 10)
  - n: 4
    tasks:
      - [add, "E:フライパン", "A:サラダ油"]   # 深さ1cm: quantity
      - [heat, "S:170℃"]
  - n: 5
    tasks:
      - [add, "F:@3"]
      - [mix]                       # ? 転がす is listed under mix (rotating the pieces in the oil)
      - [bake, "S:2分"]             # 揚げ焼きにする
  - n: 6
    tasks:
      # きつね色になったら: a state
      - [drain]                     # 油を切る
      - [transfer, "T:キッチンペーパー", "U:バット"]   # ? 敷いた: relative clause (rule 12); paper lining a tray to blot typed T (webstyle6 NOTES 14)
      - [transfer, "U:バット"]      # 取り出す
  - n: 7
    excluded: conditional           # 〜場合は (webstyle6 NOTES 6)
