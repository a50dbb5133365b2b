# Gold for h06-komatsuna-ohitashi.txt (webstyle4, writer h: home cook; written and annotated blind from the spec; CC0-1.0).
# One step a line; the ※ remark after the last 。 of step 6 is its own sentence.
id: h06-komatsuna-ohitashi
recipe: h06-komatsuna-ohitashi.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:小松菜"]   # cut-off compound: the first verb (rule 4); 根元 only locates, not coded
      - [wash, "S:よく"]
      - [cut]
      - [trim, "F:しめじ"]
      - [mix]               # the loosen verb is listed under mix
  - n: 2
    tasks:
      - [add, "E:小鍋|鍋", "A:だし汁", "A:しょうゆ", "A:みりん"]   # group ＊
      - [boil]              # ひと煮立ちさせる is boil
      - [heat_off]
      - [rest]
  - n: 3
    tasks:
      - [boil, "E:鍋", "A:お湯|湯"]
      - [add, "F:小松菜"]   # 茎から only says which end goes in first: not coded
      - [parboil, "S:1分"]
  - n: 4
    tasks:
      - [transfer, "A:冷水|水"]   # take into cold water (取る into something)
      - [drain, "S:しっかり"]
      - [parboil, "A:お湯|湯", "F:しめじ", "S:さっと"]
      - [drain, "U:ザル"]
  - n: 5
    tasks:
      - [add, "F:@2", "F:小松菜", "F:しめじ"]   # a reference as destination is an F code
      - [rest, "E:冷蔵庫", "S:30分以上|30分"]   # the let-flavours-settle verb is rest
  - n: 6
    tasks:
      - [transfer, "U:器"]
      - [transfer, "F:かつお節"]
    dropped: [conditional]   # ? ※ note carrying a condition (〜場合は): conditional (NOTES 6)
