# Gold for b19-kinpira-gobo.txt (written for this project, CC0-1.0). One step a line; ● marks a group.
id: b19-kinpira-gobo
recipe: b19-kinpira-gobo.txt
steps:
  - n: 1
    tasks:
      - [peel, "F:ごぼう", "T:アルミホイル"]  # ? 皮をこそげる (scrape the skin off) taken as peel; foil used in the hand as a tool is T (section 1)
      - [cut]
      - [marinate, "A:水", "S:5分"]  # さらす
      # アクを抜く (draw out bitterness by soaking) is not アクを取る (skim): no task
      - [drain, "U:ザル"]
      - [cut, "F:にんじん"]
      - [trim, "A:赤唐辛子"]  # chilli is A; the removed 種 is not coded
      - [cut]
  - n: 2
    tasks:
      - [add, "E:フライパン", "A:ごま油", "A:赤唐辛子"]
      - [heat, "C:low"]
      - [add, "F:ごぼう"]  # 香りが立ったら is a state clause
      - [stir_fry, "C:medium", "S:2分"]
      - [add, "F:にんじん"]
      - [stir_fry, "S:1分"]  # さらに is a sequence word
  - n: 3
    tasks:
      - [add, "A:砂糖", "A:しょうゆ", "A:みりん", "A:酒"]  # ● expands in list order
      - [stir_fry]  # ? 炒め煮にする (a fused stir-fry-and-simmer noun) takes its first verb, as compounds do (rule 4)
      - [sprinkle, "F:白いりごま"]
  - n: 4
    tasks:
      - [rest]  # 粗熱が取れたら (rule 3)
      - [add, "U:保存容器"]
    dropped: [comment]
