# Gold for o02-rice-curry.json (webstyle11, writer o: an unproofed OCR transcription of a Showa cookbook posted as
# JSON-LD; written and annotated blind from the spec; CC0-1.0). A list of plain strings; a stray 』, a ｜ rule mark
# inside 火｜から, a page number as the last item.
id: o02-rice-curry
recipe: o02-rice-curry.json
steps:
  - n: 1
    tasks:
      - [cut, "F:牛肉"]               # 一寸角位に: a size
      - [sprinkle, "A:塩", "A:胡椒|こしょう"]   # ふりかけて置く: 置く an auxiliary; 少し: the amount sprinkled, not S; the stray 』 gives nothing
  - n: 2
    tasks:
      - [cut, "F:玉葱|玉ねぎ"]        # 刻む; 薄く: not S
      - [peel, "F:馬鈴薯|じゃがいも", "F:人参|にんじん"]
      - [cut]                         # 賽の目に切つて置くこと
  - n: 3
    tasks:
      - [dissolve, "E:鍋", "A:ヘット|ヘット（牛脂）|牛脂"]   # 溶かす; ? beef fat typed A like ラード; 厚手の: no code
      - [add, "F:玉葱|玉ねぎ"]
      - [stir_fry, "S:よく"]          # 狐色になる迄: a state
      - [add, "F:肉|牛肉"]            # 次に: not S
      - [stir_fry]
  - n: 4
    tasks:
      - [sprinkle, "F:メリケン粉|小麦粉", "A:カレー粉"]   # 振り入れる (rule 4)
      - [heat, "C:low"]               # 弱火にする; 焦げぬやう: a negated purpose, no task
      - [stir_fry, "S:三分|3分", "S:よく"]   # 炒め合はせる
  - n: 5
    tasks:
      - [pour, "A:水", "S:少しづつ|少しずつ"]   # 注ぎ入れる (rule 4)
      # ? のばす (thin the roux with water): the listed shape row is plainly another sense, no task (rule 15)
      - [add, "F:馬鈴薯|じゃがいも", "F:人参|にんじん"]
      - [cover]
      - [simmer, "S:三十分|30分"]     # 煮込む
  - n: 6
    tasks:
      - [season, "A:塩"]              # 味を調へる
      - [heat_off]                    # ? 火｜から下ろす: 火から下ろす with an OCR rule mark inside; 見る has no row
  - n: 7
    tasks:
      - [transfer, "U:皿", "F:御飯|ご飯"]   # 盛る; 温かい: an adjective, no code
      - [pour, "F:カレー"]            # かける; 供する has no row
  - n: 8
    excluded: comment                 # 附記: advice after the fact (〜が宜しい, rule 8)
  - n: 9
    excluded: comment                 # ? a page number (an editorial line, rule 16)
