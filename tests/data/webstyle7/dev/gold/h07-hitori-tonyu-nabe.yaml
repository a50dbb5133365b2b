# Gold for h07-hitori-tonyu-nabe.txt (webstyle7, writer h: a busy single person's blog; written and annotated blind
# from the spec; CC0-1.0). Steps are blocks numbered 「1.」, each line ends a sentence; a one-person nabe.
id: h07-hitori-tonyu-nabe
recipe: h07-hitori-tonyu-nabe.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:白菜"]             # 芯と葉に分ける, read as cut like 小房に分ける (webstyle6 NOTES 9)
      - [cut]                       # 芯はそぎ切り: parallel construction, elided verb (rule 4); 芯, 葉: parts
      - [cut]                       # 葉はざく切り
      - [trim, "F:しめじ"]          # 石づきを取る
      - [mix]                       # ? ほぐす is listed under mix, taken as written (separating the clumps)
      - [cut, "F:豆腐|絹ごし豆腐"]   # ? 4等分, with the verb of the parallel clause (rule 4)
      - [cut, "F:にら"]
  - n: 2
    tasks:
      - [add, "E:土鍋|鍋", "F:無調整豆乳|豆乳", "A:水", "A:白だし", "F:すりごま（白）|すりごま|ごま"]   # the group by its name; soy milk typed F like milk
      - [mix]
      - [heat, "C:medium"]          # 中火にかける
      # second line kept: it has an action; 沸騰させると is hypothetical
      - [boil]                      # ? ふつふつしてきたら as 煮立つ (webstyle6 NOTES 9)
      - [heat, "C:low"]             # 弱火にする
  - n: 3
    tasks:
      - [add, "F:白菜", "F:豚肉|豚こま切れ肉", "F:しめじ"]   # 白菜の芯: the part is not coded
      - [cover]
      - [simmer, "S:5分"]
    dropped: [conditional]          # ? 途中でアクが出たら…すくって: hangs on what is seen (webstyle6 NOTES 6)
  - n: 4
    tasks:
      - [add, "F:白菜", "F:豆腐|絹ごし豆腐", "S:2分"]   # ? the verbless 2分 goes with the operation before it (webstyle6 NOTES 10)
      - [transfer, "F:にら"]        # のせる; 最後に: not S
      - [boil]                      # ひと煮立ちさせたら
      - [heat_off]
  - n: 5
    excluded: comment               # ? 鍋ごと食卓へ (a carry, no row); a house habit; 〜ても美味しい
