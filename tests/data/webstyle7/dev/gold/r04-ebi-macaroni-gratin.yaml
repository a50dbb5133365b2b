# Gold for r04-ebi-macaroni-gratin.txt (webstyle7, writer r: a restaurant chef's column; written and annotated
# blind from the spec; CC0-1.0). Steps are blocks numbered 「1　」 (full-width space), each line ends a sentence;
# headings on the number's line (steps 1, 2, 4); groups ＜A＞ ＜B＞; oven.
id: r04-ebi-macaroni-gratin
recipe: r04-ebi-macaroni-gratin.txt
steps:
  - n: 1
    tasks:
      - [trim, "F:えび|むきえび"]   # 背ワタを取る
      - [sprinkle, "F:片栗粉|片栗粉（下処理用）"]   # まぶす
      - [knead]                     # もむ
      - [wash, "A:水"]
      - [wipe]                      # ふき取る; 水気 not coded (rule 6)
      - [cut, "F:玉ねぎ"]           # parallel construction (rule 4)
      - [trim, "F:マッシュルーム"]  # 石づきを落とす: trim (webstyle6 NOTES 9)
      - [cut]
    dropped: [not-procedure]        # heading 下ごしらえ
  - n: 2
    tasks:
      - [boil, "E:鍋", "A:湯"]      # 湯を沸かす; たっぷり: quantity
      - [add, "A:塩|塩（ゆで用）"]
      - [parboil, "F:マカロニ"]     # 表示時間より1分短く: a difference, not S (webstyle6 NOTES 13)
      - [drain, "U:ざる|ザル"]      # ざるにあげる
    dropped: [not-procedure]        # heading マカロニをゆでる
  - n: 3
    tasks:
      - [add, "E:フライパン", "A:バター|バター（具用）"]
      - [dissolve, "C:medium"]      # 溶かす
      - [stir_fry]                  # ? 玉ねぎがしんなりするまで: a state clause, its food not coded (rule 2b)
      - [add, "F:えび|むきえび", "F:マッシュルーム"]
      - [sprinkle, "A:白ワイン"]    # ふる; えびの色が変わったら: a state
      - [boil]                      # アルコールを飛ばす
      - [heat_off]
      - [parboil, "F:マカロニ"]     # ? ゆでたマカロニ: relative clause recalling step 2 (rules 2, 12)
      - [add, "F:マカロニ"]
      - [mix]
  - n: 4
    tasks:
      - [add, "E:鍋", "A:バター"]   # Aのバター: the named member; 別の: no code
      - [dissolve, "C:low"]
      - [sprinkle, "F:薄力粉"]      # ふり入れる (rule 4)
      - [mix, "T:木べら|ヘラ", "S:絶えず"]   # ? 絶えず read as a frequency adverb (as 時々)
      - [stir_fry, "S:2分"]
    dropped: [not-procedure, comment]   # heading; 〜れば…合図です: a guide (webstyle6 NOTES 5)
  - n: 5
    tasks:
      - [add, "F:牛乳|牛乳（冷たいもの）", "S:一度に"]
      - [mix, "T:泡立て器", "S:手早く"]
      - [heat, "C:medium"]          # 中火にする
      - [mix]                       # こするように: a simile; 鍋底: a part
      - [simmer, "S:5分"]           # とろみがつくまで: a state
      - [season, "A:塩", "A:ナツメグ"]
    dropped: [comment]              # warning; 加えると is hypothetical
  - n: 6
    tasks:
      - [heat, "E:オーブン", "S:220℃"]
  - n: 7
    tasks:
      - [add, "E:フライパン", "F:@3", "F:ベシャメルソース|ソース"]   # a container with a reference (rule 10); 2/3: quantity
      - [mix]                       # 全体: no code
      - [spread, "A:バター|バター（分量外）", "U:耐熱皿", "S:薄く"]   # ? 塗った: relative clause, head coded on both (rule 12); 薄く as degree
      - [add, "U:耐熱皿"]
  - n: 8
    tasks:
      - [pour, "F:ソース|ベシャメルソース"]   # かける; 残りの: quantity; ならす has no row
      - [sprinkle, "F:ピザ用チーズ|チーズ", "F:パン粉"]   # Bのチーズとパン粉: the named members
  - n: 9
    tasks:
      - [bake, "E:オーブン", "S:220℃", "S:10〜12分", "S:こんがりと|こんがり"]   # ? 焼き色がつくまで焼く is one bake (rule 2a), the adverb taken on it
  - n: 10
    tasks:
      # 焼き上がったら restates the bake (rule 13)
      - [sprinkle, "F:パセリ|パセリ（みじん切り）"]
      # ? お出しする (serve at table): 出す here is not "take out", no task
    dropped: [conditional]          # 〜の場合は (webstyle6 NOTES 6)
