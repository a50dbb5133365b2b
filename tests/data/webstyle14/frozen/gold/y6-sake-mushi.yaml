# Gold for y6-sake-mushi.txt (webstyle14, writer y: a 薬膳 blogger; written and annotated blind from the spec;
# CC0-1.0). Recipe data, `1.`, mark ★.
id: y6-sake-mushi
recipe: y6-sake-mushi.txt
steps:
  - n: 1
    tasks:
      - [sprinkle, "F:鮭|生鮭", "A:塩"]   # 鮭は…ふって: the topic on the first task
      - [rest, "S:10分"]
      - [wipe, "T:キッチンペーパー"]  # 拭き取る; 出てきた水分: what a wipe removes
  - n: 2
    tasks:
      - [peel, "F:れんこん"]
      - [cut]                         # 輪切り; 5mm厚さ: a size
      - [marinate, "A:酢水"]          # ? さらす; vinegared water is a water (A)
      - [cut, "F:しめじ"]             # 小房に分ける (listed cut)
      - [cut, "F:生姜"]               # 千切り
  - n: 3
    tasks:
      - [transfer, "U:耐熱皿", "F:れんこん"]   # 敷く (things)
      - [transfer, "F:鮭|生鮭", "F:しめじ", "F:生姜"]   # のせる
      - [pour, "A:酒"]                # 回しかける
  - n: 4
    tasks:
      - [add, "E:蒸し器"]             # ? 蒸気の上がった: a state (上がる has no row); a steamer read as E (stays on the stove); 皿ごと: not coded
      - [steam, "C:high", "S:12分"]
    dropped: [comment]                # ? a POINT line: advice worded as an instruction in a note (rule 8), though 沸かす is boil
  - n: 5
    excluded: conditional             # 〜場合は…ても大丈夫: an alternative on a circumstance
  - n: 6
    tasks:
      - [mix, "A:ポン酢", "A:ごま油"] # 混ぜ合わせる; ★ members; たれを作る: 作る has no row
  - n: 7
    tasks:
      - [transfer, "U:器"]
      - [pour, "F:たれ"]              # かける; the recipe's own sauce (F)
      - [cut, "F:三つ葉"]             # ざく切りにした (rule 12)
      - [transfer, "F:三つ葉"]        # のせる
