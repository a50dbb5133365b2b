# Gold for h07-tsunamayo-onigiri.txt (webstyle11, writer h: a children's hiragana recipe; written and annotated blind
# from the spec; CC0-1.0). A step reference that names the wrong step (「2の ツナマヨ」: the mixing is step 3).
id: h07-tsunamayo-onigiri
recipe: h07-tsunamayo-onigiri.txt
steps:
  - n: 1
    tasks:
      - [microwave, "E:でんしレンジ|電子レンジ", "F:パックごはん|ごはん", "S:2ふん|2分"]   # レンジで あたためる
    dropped: [comment]                # ? a safety line (とりだす ときは…たのんでね: the taking-out is the adult's, the main verb 頼む)
  - n: 2
    tasks:
      - [drain, "T:スプーン", "S:よく"]   # あぶらを きる (油 not coded, rule 6); あける has no row, its food not coded
  - n: 3
    tasks:
      - [add, "U:ボウル", "F:ツナ|ツナかん", "A:マヨネーズ"]
      - [mix]
  - n: 4
    tasks:
      - [transfer, "U:ラップ"]        # ? ひろげる of the sheet: the listed transfer as written
      - [sprinkle, "A:しお|塩", "S:ぱらぱら"]   # ? ぱらぱら as S (manner)
      - [transfer, "F:ごはん|パックごはん"]   # のせる; はんぶん: a quantity
  - n: 5
    tasks:
      - [transfer, "F:@2|ツナマヨ"]   # rule 10: written as the number says, though the mixture is step 3's
      - [wrap, "U:ラップ"]            # つつむ
      - [shape, "S:ぎゅっぎゅっと"]   # ? にぎる (shape rice by hand) read as 形を整える (rule 15); ぎゅっぎゅっと as S
  - n: 6
    tasks:
      - [cover, "U:ラップ"]           # ? ラップを はずす read as uncovering (webstyle10 NOTES 9), not trim
      - [wrap, "F:のり|やきのり"]     # まく
  - n: 7
    excluded: comment                 # ? repeat for the rest (つくる has no row)
  - n: 8
    dropped: [not-procedure, comment]
