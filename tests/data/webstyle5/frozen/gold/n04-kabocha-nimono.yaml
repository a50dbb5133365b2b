# Gold for n04-kabocha-nimono.txt (webstyle5, writer n: food blogger; written and annotated blind from the spec; CC0-1.0).
# Steps are blocks separated by blank lines; each line of a block ends a sentence.
id: n04-kabocha-nimono
recipe: n04-kabocha-nimono.txt
steps:
  - n: 1
    tasks:
      - [trim, "F:かぼちゃ", "T:スプーン"]   # 種とワタを取り除く; parts not coded
      - [cut]                      # 3〜4cm角: size, not S
    dropped: [comment]             # 〜ておくと…なります remark (NOTES 5); the aside inside it gives nothing
  - n: 2
    tasks:
      - [transfer, "E:鍋", "F:かぼちゃ"]   # 並べる; 皮を下にして and the no-overlap clause only locate
      - [add, "A:水", "A:砂糖", "A:みりん", "A:しょうゆ", "A:塩"]   # group 【A】
    dropped: [comment]             # reassurance with a bracketed conditional aside (rule 1)
  - n: 3
    tasks:
      - [heat, "C:medium"]         # 中火にかける
      - [boil]
      - [cover, "U:アルミホイル"]
      - [heat, "C:low"]
      - [simmer, "T:竹串", "S:12〜15分"]   # ? the skewer named in the until-state clause attaches to the next task (rules 2b, 5, as puripuri-3 step 6); そのまま no code
    dropped: [comment]             # 〜すると煮くずれるので…我慢です: a warning, no instruction
  - n: 4
    tasks:
      - [heat_off]
      - [rest]                     # 冷ます; 味を含ませる is no listed operation (NOTES 10)
    dropped: [comment]             # ? 時間があれば…のがおすすめです: advice (おすすめ) rather than a conditional instruction (NOTES 5)
  - n: 5
    tasks:
      - [transfer, "U:器"]
      - [pour, "F:煮汁"]           # a recipe's own 煮汁 is F (section 1); いただく is no operation
    dropped: [comment]             # closing line
