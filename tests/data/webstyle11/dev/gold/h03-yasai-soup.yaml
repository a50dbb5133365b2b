# Gold for h03-yasai-soup.json (webstyle11, writer h: a children's hiragana recipe; written and annotated blind from
# the spec; CC0-1.0). JSON-LD, a list of plain strings.
id: h03-yasai-soup
recipe: h03-yasai-soup.json
steps:
  - n: 1
    tasks:
      - [wash, "F:やさい|野菜", "S:よく"]   # the safety phrase is inside a sentence with an action
  - n: 2
    tasks:
      - [peel, "F:にんじん", "T:ピーラー"]   # かわを むく
  - n: 3
    tasks:
      - [cut, "T:ほうちょう|包丁", "F:にんじん", "F:たまねぎ|玉ねぎ", "F:キャベツ"]   # one verb with a list of objects; 1cmくらいの しかく: a size
    dropped: [comment]                # ねこのての おやくそく: a safety reminder
  - n: 4
    tasks:
      - [add, "E:なべ|鍋", "A:みず|水", "A:コンソメ|コンソメ（かたまり）"]
      - [heat, "C:medium"]            # ちゅうびに かける
  - n: 5
    tasks:
      - [boil, "S:ぐつぐつ"]          # ? わく (沸く) read as the intransitive of 沸かす (rule 14); ぐつぐつ like コトコト
      - [cut, "F:やさい|野菜"]        # ? きった やさい: a relative clause (rule 12), not the operation just before (rule 13)
      - [add, "F:やさい|野菜", "F:ウインナー"]
  - n: 6
    tasks:
      - [cover]
      - [simmer, "C:low", "S:10ぷん|10分"]
  - n: 7
    tasks:
      - [season, "A:しお|塩", "A:こしょう"]   # あじを ととのえる; やわらかく なったら: a state
    dropped: [no-cooking]             # tasting (rule 8)
  - n: 8
    tasks:
      - [transfer, "U:スープカップ"]  # よそう (webstyle10 NOTES 9); できあがり in the same sentence
  - n: 9
    excluded: comment                 # eating advice
