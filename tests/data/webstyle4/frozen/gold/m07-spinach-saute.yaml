# Gold for m07-spinach-saute.txt (webstyle4, writer m: recipe media; written and annotated blind from the spec; CC0-1.0).
# One step a line; 「：」 separates name and quantity in the ingredient list (NOTES 3).
id: m07-spinach-saute
recipe: m07-spinach-saute.txt
steps:
  - n: 1
    tasks:
      - [wash, "F:ほうれん草", "S:よく"]
      - [cut]                    # cut-off compound; 根元 not coded
      - [cut]
      - [cut, "F:ベーコン"]
      - [drain, "F:コーン"]      # what it removes (缶汁) is not coded (rule 6)
  - n: 2
    tasks:
      - [dissolve, "E:フライパン", "A:バター", "C:medium"]
      - [stir_fry, "F:ベーコン", "S:1分"]
  - n: 3
    tasks:
      - [add, "F:茎|ほうれん草"]   # ? a part acted on as a food: part|food (NOTES 11)
      - [stir_fry, "S:30秒"]
      - [add, "F:葉|ほうれん草", "F:コーン"]   # ?
      - [stir_fry, "C:high", "S:さっと"]
  - n: 4
    tasks:
      - [sprinkle, "A:塩", "A:こしょう"]
      - [pour, "A:しょうゆ"]     # ? 鍋肌 (the pan's inner wall) only locates: not coded (NOTES 11)
      - [mix]                    # ひと混ぜする is mix (rule 15)
    dropped: [comment]           # コツ remark after the last 。, its own sentence
  - n: 5
    tasks:
      - [transfer, "U:器"]
