# Gold for k05-takoyaki.json (webstyle12, writer k: a 関西弁 food blogger; written and annotated blind from the spec;
# CC0-1.0). JSON-LD, recipeInstructions a list of plain strings; a `tool` list (not annotated).
id: k05-takoyaki
recipe: k05-takoyaki.json
steps:
  - n: 1
    tasks:
      - [cut, "F:ゆでだこ"]           # a parallel construction (rule 4): one task per food
      - [cut, "F:青ねぎ"]             # 小口切り
      - [cut, "F:紅しょうが"]         # みじん切りにしとく
  - n: 2
    tasks:
      - [crack, "U:ボウル", "F:卵"]   # 割りほぐす (rule 4)
      - [add, "A:だし", "A:醤油"]
      - [mix]
      - [add, "F:薄力粉"]             # ? ふるい入れる: ふるう has no row, read by 入れる (as g06 4); そこへ: no code
      - [mix, "T:泡立て器"]           # ダマがなくなるまで: a state; 生地の完成や in the same sentence
  - n: 3
    dropped: [comment, conditional]   # ? 休ませといたら…トロっとなるで: a hypothetical result (webstyle11 NOTES 8); 時間ない人は…飛ばしてええ
  - n: 4
    tasks:
      - [heat, "E:たこ焼き器", "C:high"]
      - [spread, "T:油引き", "A:油|サラダ油"]   # ? 塗る; an oil brush typed T; 穴に: no code; たっぷり not S
    dropped: [comment]                # 煙が出たら準備OK: a state remark
  - n: 5
    tasks:
      - [pour, "F:生地", "S:一気に"]  # 流し入れる; あふれるぐらいまで: a state
    dropped: [comment]
  - n: 6
    tasks:
      - [add, "F:たこ|ゆでだこ"]      # 落とす (into, section 3); 1個ずつ: no code
      - [sprinkle, "F:天かす", "F:青ねぎ", "F:紅しょうが", "S:ばらっと"]   # ? ばらっと as S (webstyle11 ぱらぱら)
  - n: 7
    tasks:
      - [cut, "S:2〜3分", "T:ピック", "F:生地"]   # ? 2〜3分して: する has no row, its duration attaches to the next task (rule 5); 切り離す (rule 4: 切る); はみ出した: no row
      - [flip, "S:くるっと", "S:90度"]   # ? 回す (turning a ball in its cup) read as 返す (rule 15); くるっと, 90度 as S
  - n: 8
    tasks:
      - [mix, "T:ピック", "S:ころころ"]   # ? 転がす (section 3: mix); 全部回したら restates the turn (rule 13); ころころ as S (webstyle11)
      - [bake, "S:8分"]               # カリッとなるまで: a state
  - n: 9
    tasks:
      - [transfer, "U:舟皿"]          # ? 取る into something; a paper tray typed U
      - [pour, "A:ソース|たこ焼きソース", "A:マヨ|マヨネーズ", "F:かつお節", "F:青のり"]   # かける, one verb for the four
    dropped: [comment]
  - n: 10
    excluded: comment                 # beer
