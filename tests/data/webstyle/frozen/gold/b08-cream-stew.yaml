# Gold for b08-cream-stew.txt (written for this project, CC0-1.0). One step a line; every heading fused with no separator.
id: b08-cream-stew
recipe: b08-cream-stew.txt
steps:
  - n: 1
    tasks:
      - [trim, "F:鶏肉|鶏もも肉"]  # the removed 脂 is not coded
      - [cut]
      - [sprinkle, "A:塩", "A:こしょう"]
      - [cut, "F:玉ねぎ"]  # parallel construction, verb elided after くし形切り
      - [cut, "F:にんじん"]
      - [peel, "F:じゃがいも"]
      - [cut]
      - [marinate, "A:水"]
      - [drain, "U:ザル"]  # ザルにあげる
      - [cut, "F:ブロッコリー"]  # 小房に分ける
      - [peel, "S:厚めに"]  # 茎の皮: the stem only qualifies the removed skin, as 茎部分の皮 in puripuri-7
      - [cut]  # 食べやすく is a cut shape, not S
    dropped: [not-procedure]
  - n: 2
    tasks:
      - [add, "F:ブロッコリー", "U:耐熱容器"]
      - [sprinkle, "A:水"]
      - [cover, "U:ラップ", "S:ふんわり"]  # ? ラップをかける is the idiom for the listed ラップをする (かける here is not pour)
      - [microwave, "E:電子レンジ", "S:1分半"]  # ? 電子レンジにかける taken as the listed レンジで加熱する; 600W is power, not S
      - [cover, "U:ラップ"]  # ? ラップを外す taken as uncovering (like 蓋を取る), not trim
      - [drain, "U:ザル"]
      - [rest]  # 冷ます
    dropped: [not-procedure, comment]  # 〜のがポイントです
  - n: 3
    tasks:
      - [add, "E:鍋", "A:バター"]
      - [heat, "C:medium"]  # 弱めの中火にかける
      - [dissolve, "A:バター"]  # バターが溶けたら (rule 14)
      - [add, "F:鶏肉|鶏もも肉"]  # ? 皮目から (skin side first) read as manner, not a destination: no code
      - [add, "F:玉ねぎ", "F:にんじん", "F:じゃがいも"]  # 色が変わったら is a state clause
      - [stir_fry]  # 透き通るまで is a state clause
    dropped: [not-procedure]
  - n: 4
    tasks:
      - [heat]  # 火を弱める: heat, no heat word written
      - [sprinkle, "F:小麦粉"]  # ふり入れる takes its first verb (rule 4)
      - [stir_fry, "T:木べら", "S:2分"]
    dropped: [not-procedure, comment]
  - n: 5
    tasks:
      - [add, "A:水", "A:コンソメ|顆粒コンソメ"]
      - [mix]
      - [boil]
      - [heat, "C:low"]
      - [cover]
      - [simmer, "S:15分"]
      - [mix, "S:時々", "T:木べら"]  # 焦げつかないように is a purpose clause
    dropped: [not-procedure]
  - n: 6
    tasks:
      - [pour, "F:牛乳", "S:3回"]  # 注ぎ入れる is pour (rule 4); 3回に分けて is a count
      - [mix, "T:ゴムベラ", "S:よく"]  # そのつど is a sequence word
      - [simmer, "C:low", "S:5分"]
    dropped: [not-procedure, comment, comment]  # 〜のがコツです; 〜ましょう
  - n: 7
    tasks:
      - [add, "F:@2|ブロッコリー"]
      - [simmer]  # ? ひと煮する (noun+する of 煮る) taken as simmer
      - [season, "A:塩", "A:こしょう"]
      - [transfer, "U:器"]  # 温かいうちにいただく is not an operation
    dropped: [not-procedure, conditional]  # 〜ようなら
