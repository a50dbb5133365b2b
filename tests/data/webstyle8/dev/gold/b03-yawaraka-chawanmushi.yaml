# Gold for b03-yawaraka-chawanmushi.txt (webstyle8, writer b: a baby-food / elder-care / dietitian site; written and
# annotated blind from the spec; CC0-1.0). Steps are blocks numbered 「1　」 (a full-width space); the long recipe;
# steamed in a frying pan (a cloth lining the pan, foil lids), a skewer check.
id: b03-yawaraka-chawanmushi
recipe: b03-yawaraka-chawanmushi.txt
steps:
  - n: 1
    tasks:
      - [trim, "F:ささみ|鶏ささみ"]   # 筋を取り除く
      - [cut, "T:包丁"]               # ? 包丁でたたく (mincing) as 刻む (rule 15); ミンチ状にする: no row
      - [cut, "F:にんじん"]           # いちょう切り, verb elided (rule 4)
      - [trim, "F:しいたけ|生しいたけ"]   # 石づきを取る
      - [cut]                         # みじん切り
  - n: 2
    tasks:
      - [boil, "E:小鍋|鍋", "A:湯"]   # 沸かす
      - [add, "F:にんじん"]
      - [parboil, "S:5分"]            # ほど dropped
      # やわらかくなったら: a state
      - [add, "F:しいたけ|生しいたけ", "F:ささみ|鶏ささみ"]
      - [parboil, "S:2分"]
      - [drain, "U:ザル"]             # ザルにあげる
      - [mix, "F:ささみ|鶏ささみ"]    # ? ほぐす (shredding) as listed (webstyle7 NOTES 11b); 使う has no row
  - n: 3
    tasks:
      - [crack, "U:ボウル|ボール", "F:卵"]   # 割り入れる (rule 4)
      - [mix, "T:菜箸", "S:静かに"]   # ? 溶きほぐす; 静かに as a manner adverb; 白身を切るように: a simile
    dropped: [comment]                # 泡立てると…注意しましょう: hypothetical, a warning
  - n: 4
    tasks:
      - [microwave, "A:だし汁|だし", "E:電子レンジ", "S:40秒"]   # レンジで温める; （600W）: an aside; 人肌にする: no row
      - [add, "A:うすくち醤油|醤油", "A:みりん", "A:塩"]
      - [dissolve]                    # 溶かす
    dropped: [comment]                # a warning (熱すぎる…と…ので…してください)
  - n: 5
    tasks:
      - [add, "U:ボウル|ボール", "F:@3", "F:@4", "S:少しずつ"]   # 3のボウル: the container plus F:@3 (rule 10)
      - [mix, "T:菜箸"]               # 加えながら混ぜる
      - [drain, "F:卵液", "U:茶こし", "S:2回"]   # ? こす; 茶こし (a strainer) typed U as ザル; なめらかにする: no row
  - n: 6
    tasks:
      - [add, "U:器", "F:@2|具"]      # 2の具 (rule 10); 等分に: a quantity
      - [pour, "F:卵液", "S:静かに"]
      - [skim, "T:スプーン"]          # ? 泡を取り除く as アクを取る (webstyle7 NOTES 11a); the foam is not coded (rule 6)
      - [cover, "U:器", "U:アルミホイル"]   # a sheet that covers is U
  - n: 7
    tasks:
      - [transfer, "E:フライパン", "U:布巾|ふきん"]   # ? 敷く; a cloth that lines the pan typed U by use (section 1)
      - [transfer, "U:器"]            # 並べる
      - [pour, "A:熱湯|湯"]           # 器の高さの1/3くらいまで: a quantity
      - [cover]
      - [heat, "C:high"]              # 強火にかける
  - n: 8
    tasks:
      - [boil]                        # 再び沸騰したら (rule 3)
      - [heat, "C:low"]               # 弱火にする
      - [steam, "S:12〜15分"]
    dropped: [no-cooking, conditional]   # the skewer check (webstyle7 NOTES 6); 〜場合は
  - n: 9
    tasks:
      - [heat_off]
      - [rest, "S:5分"]               # おく with a duration (rule 11); そのまま: no code; 余熱で落ち着かせる: no row
      - [parboil, "F:三つ葉", "S:さっと"]
      - [cut]                         # 刻む; 細かく: a size
      - [serve]                       # 飾る; 上に: a place
  - n: 10
    tasks:
      - [rest, "S:60℃"]               # ? 冷ます; 60℃程度まで: a temperature (rule 7) as written, 程度 dropped; 提供する has no row
    dropped: [comment]                # ? ※ line: advice, although worded 〜方は (rule 8)
