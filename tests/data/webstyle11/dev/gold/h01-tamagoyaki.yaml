# Gold for h01-tamagoyaki.txt (webstyle11, writer h: a children's hiragana recipe; written and annotated blind from the
# spec; CC0-1.0). Words in hiragana with spaces between them; kanji in brackets after a word (furigana reversed).
id: h01-tamagoyaki
recipe: h01-tamagoyaki.txt
steps:
  - n: 1
    excluded: no-cooking              # ? washing hands: 洗う, but of the cook, not of a food
  - n: 2
    tasks:
      - [crack, "U:ボウル", "F:たまご|卵"]   # わりいれる (rule 4)
    dropped: [conditional]            # からが はいったら…とってね: only if shell falls in
  - n: 3
    tasks:
      - [add, "A:さとう|砂糖", "A:しお|塩"]
      - [mix, "T:はし|菜箸|箸", "S:よく"]   # the bracketed kanji gives no codes of its own (rule 1)
  - n: 4
    tasks:
      - [add, "E:フライパン", "A:サラダあぶら|サラダ油"]
      - [heat, "C:medium"]            # ちゅうびで あたためる (中火, 温める)
    dropped: [comment]                # a safety line
  - n: 5
    tasks:
      - [pour, "F:たまごえき|卵液"]   # ながしいれる; ぜんぶ: a quantity
      - [mix, "T:はし|菜箸|箸", "S:ぐるぐる"]   # ? ぐるぐる as S (webstyle10 NOTES 18)
  - n: 6
    tasks:
      - [wrap, "T:フライがえし|フライ返し", "S:くるくる"]   # まく (巻く); ? はしから is 端から (the edge), not 箸: no code; くるくる as S; かたまったら: a state
  - n: 7
    tasks:
      - [transfer, "U:おさら|皿"]     # とりだす onto a plate
      - [rest, "S:すこし|少し"]       # ? さます; すこし read as an adverb of degree (S), not a quantity
      - [cut]                         # きる
    dropped: [comment]                # a safety line about the knife
  - n: 8
    dropped: [not-procedure, comment]   # できあがり！; じょうずに できたかな？
