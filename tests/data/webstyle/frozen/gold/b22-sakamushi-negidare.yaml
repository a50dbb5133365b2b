# Gold for b22-sakamushi-negidare.txt (written for this project, CC0-1.0). One step a line, headings fused by a full-width space.
id: b22-sakamushi-negidare
recipe: b22-sakamushi-negidare.txt
steps:
  - n: 1
    tasks:
      - [trim, "F:鶏肉|鶏むね肉"]  # the removed skin is not coded
      - [cut, "T:包丁"]  # 切り込みを入れる; 厚い部分 is not a food word; 厚みを均一にする is not an operation
      - [knead, "T:フォーク", "A:砂糖", "A:塩"]  # 穴をあける is not in the table: its T word attaches to the next task (rule 5); の順に is a sequence
      - [add, "U:ポリ袋"]
      - [rest, "E:冷蔵庫", "S:30分"]  # ? refrigerator typed E (as in b07); 置く with a duration (rule 11)
    dropped: [not-procedure, comment]
  - n: 2
    tasks:
      - [cut, "F:長ねぎ"]
      - [add, "U:耐熱ボウル", "A:しょうゆ", "A:酢", "A:みりん"]  # only the members the sentence names
      - [microwave, "E:電子レンジ", "S:30秒"]
      - [boil]  # (アルコールを)飛ばす is a listed boil; ? アルコール is part of the listed phrase and not an ingredient: not coded
      - [rest]  # 粗熱が取れたら (rule 3)
      - [add, "F:長ねぎ", "A:ごま油", "F:白いりごま"]
      - [mix]
    dropped: [not-procedure]
  - n: 3
    tasks:
      - [transfer, "E:フライパン", "F:長ねぎの青い部分", "F:しょうがの皮"]  # 敷く (things) is transfer
      - [transfer, "F:@1|鶏肉|鶏むね肉"]  # のせる
      - [pour, "A:酒"]  # 回しかける
      - [cover]
      - [heat, "C:medium"]
      - [boil]
      - [heat, "C:low"]
      - [steam, "S:8分"]
    dropped: [not-procedure, conditional]  # the microwave alternative (〜場合は)
  - n: 4
    tasks:
      - [heat_off]
      - [rest, "S:15分"]  # ? 蓋をしたまま (keeping the lid on) describes a state, not a new cover: no task
      - [heat]  # ? to the letter: 火を通す is a listed heat and does not restate the rest just instructed (rule 2a needs the same operation); 余熱 is not a C code
    dropped: [not-procedure, conditional]
  - n: 5
    tasks:
      - [transfer, "F:鶏肉|鶏むね肉"]
      - [rest]  # 粗熱を取る
      - [cut]  # そぎ切りにする; 1cm厚さ is a cut size
      - [transfer, "U:器"]
      - [pour, "F:@2|ねぎだれ"]  # ? a food named with a reference is ONE code (rule 10): the ねぎだれ group is not expanded here
    dropped: [not-procedure, comment]
