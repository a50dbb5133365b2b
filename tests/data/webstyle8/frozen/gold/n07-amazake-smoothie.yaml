# Gold for n07-amazake-smoothie.txt (webstyle8, writer n: an SNS post turned recipe; written and annotated blind from
# the spec; CC0-1.0). One step a line; a blender drink (ミキサー typed E, webstyle7 NOTES 15).
id: n07-amazake-smoothie
recipe: n07-amazake-smoothie.txt
steps:
  - n: 1
    tasks:
      - [peel, "F:バナナ"]            # 皮むく
      - [cut]                         # ちぎる; ? 適当に here is the size of the pieces, not S
  - n: 2
    tasks:
      - [add, "E:ミキサー", "F:バナナ", "F:甘酒|甘酒（米麹）", "F:豆乳|無調整豆乳", "F:きなこ", "F:氷"]   # ? ぶち込む as 入れる (rule 15); 甘酒 a drink, F; 全部: a quantity
      - [mix, "S:30秒", "S:ガーッと"] # ? (ミキサーを)回す as かき混ぜる (rule 15); ガーッと as ガッと
  - n: 3
    excluded: conditional             # 〜てなかったら…追加: an option on a judgement (追加する has no row either)
  - n: 4
    tasks:
      - [pour, "U:グラス"]            # 注ぐ
    dropped: [comment]                # a remark
  - n: 5
    excluded: comment                 # advice (〜と…なるよ) and a question; the emoji does not end the sentence
