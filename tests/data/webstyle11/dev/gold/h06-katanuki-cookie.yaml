# Gold for h06-katanuki-cookie.html (webstyle11, writer h: a children's hiragana recipe; written and annotated blind
# from the spec; CC0-1.0). HTML with JSON-LD, HowToSteps with `text` only; the body (a note for parents) not annotated.
id: h06-katanuki-cookie
recipe: h06-katanuki-cookie.html
steps:
  - n: 1
    tasks:
      - [transfer, "E:れいぞうこ|冷蔵庫", "A:バター|バター（しょくえん ふしよう）"]   # とりだす; ? 1じかん まえに: a point in time, not a duration (not S); やわらかく しておく has no row
  - n: 2
    tasks:
      - [add, "U:ボウル", "A:バター"]
      - [mix, "T:ゴムべら"]           # クリームみたいに なるまで: a state
  - n: 3
    tasks:
      - [add, "A:さとう|砂糖", "S:2かい|2回"]   # ? 2かいに わけて: わける has no row, its count attaches to the add (rule 5)
      - [mix, "S:よく"]               # そのつど: not S
  - n: 4
    tasks:
      - [add, "F:ときたまご|溶き卵|ときたまご（溶き卵）", "S:すこしずつ|少しずつ"]
      - [mix]
  - n: 5
    tasks:
      - [add, "F:こむぎこ|小麦粉|こむぎこ（はくりきこ）"]   # ? ふるいながら: ふるう (sift) has no row
      - [mix, "T:ゴムべら", "S:さっくり"]
      - [shape]                       # ? ひとまとめに する read as まとめる; こなっぽさが なくなったら: a state
  - n: 6
    tasks:
      - [wrap, "U:ラップ"]            # つつむ
      - [rest, "E:れいぞうこ|冷蔵庫", "S:30ぷん|30分"]   # やすませる
  - n: 7
    tasks:
      - [heat, "E:オーブン", "C:preheat", "S:170℃"]   # よねつ する
    dropped: [comment]                # a safety line
  - n: 8
    tasks:
      - [shape, "F:きじ|生地", "T:めんぼう"]   # のばす; 5mmの あつさに: a size
      - [cut]                         # ? かたで ぬく (cut out with a cutter) read as cutting (rule 15)
  - n: 9
    tasks:
      - [transfer, "U:てんぱん|天板", "U:クッキングシート"]   # しく
      - [transfer, "F:クッキー"]      # ならべる
  - n: 10
    tasks:
      - [bake, "E:オーブン", "S:170℃", "S:12ふん|12分"]
      - [rest, "U:てんぱん|天板"]     # さます; ? てんぱんの まま: a clause with no operation, its U word on the rest; やけたら restates the bake (rule 13)
