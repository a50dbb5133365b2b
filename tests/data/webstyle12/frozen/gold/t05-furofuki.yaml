# Gold for t05-furofuki.txt (webstyle12, writer t: a temple / 精進料理 column; written and annotated blind from the
# spec; CC0-1.0). Recipe data, steps ①…⑨, group header （柚子味噌）.
id: t05-furofuki
recipe: t05-furofuki.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:大根"]               # 輪切りにする; 三cmの厚さ: a size
      - [peel, "S:厚めに"]            # as puripuri-7
      - [cut]                         # ? 削って面取りをする: 削る has no row, 面取り (bevelling) read as a cut shape (like ささがき); 薄く not S
  - n: 2
    tasks:
      - [cut, "T:包丁"]               # ? 隠し包丁を入れる read as 包丁を入れる, with its tool (as puripuri-6)
    dropped: [comment]                # a reason
  - n: 3
    tasks:
      - [add, "E:鍋", "F:大根", "A:米のとぎ汁|とぎ汁"]   # ? rice-washing water typed A, like water
      - [heat]                        # 火にかける
      - [parboil, "S:三十分|30分"]    # 下茹でする; 竹串が通るまで: a state
  - n: 4
    tasks:
      - [wash, "F:大根", "A:水"]      # ? ぬめりを落とす: 落とす in the sense of washing off, no task (not add)
  - n: 5
    tasks:
      - [transfer, "E:土鍋", "F:昆布"]   # ? 敷く (things); 昆布 typed F (a food; the stock it makes is A)
      - [pour, "A:水"]                # ? 張る read as 注ぐ (rule 15, as t02 10)
      - [transfer, "F:大根"]          # 並べ入れる (rule 4)
      - [simmer, "C:low", "S:一時間|1時間", "S:ことことと|コトコト"]   # 炊く; ごく弱火 is C:low; ことことと as コトコト (rule 7)
    dropped: [comment]
  - n: 6
    tasks:
      - [add, "A:白味噌", "A:砂糖", "A:みりん", "E:小鍋|鍋"]   # ? 柚子味噌の材料のうち、柚子の皮以外: the group's members but one
      - [heat, "C:low"]
      - [knead, "T:木べら"]           # 練る
  - n: 7
    tasks:
      - [heat_off]                    # 火から下ろす; もったりとしたら: a state
      - [grate, "F:柚子の皮"]         # すりおろした柚子の皮: a relative clause (rule 12)
      - [mix, "F:柚子の皮"]
  - n: 8
    tasks:
      - [transfer, "U:器", "F:大根"]
      - [pour, "A:白味噌", "A:砂糖", "A:みりん", "F:柚子の皮"]   # ? 柚子味噌 is the group's name: its members, also after steps 6-7 made them one sauce (webstyle11 NOTES 4); たっぷりと not S
  - n: 9
    excluded: comment                 # a use for the broth (使う has no row)
