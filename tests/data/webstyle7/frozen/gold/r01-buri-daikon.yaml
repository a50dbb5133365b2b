# Gold for r01-buri-daikon.txt (webstyle7, writer r: a restaurant chef's column; written and annotated blind from
# the spec; CC0-1.0). Steps are blocks numbered ①…⑪; one line per block, several sentences each;
# the long recipe of the set (about 1,000 step-text characters); step ⑪ is an editorial line.
id: r01-buri-daikon
recipe: r01-buri-daikon.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:大根"]
      - [peel]                      # 厚めに: a size, not S
      - [cut]                       # ? 面取りする (bevel the edges): a cut style not listed, read as cut (rule 15); 角 is a part
    dropped: [comment, comment, conditional]   # 〜ことで…なります: a reason; ? …むいてください restates the peel with a reason (webstyle6 NOTES 5); ? 〜場合は…入れておくとよいでしょう: an option (webstyle6 NOTES 6)
  - n: 2
    tasks:
      - [add, "E:鍋", "F:大根"]
      - [pour, "F:米のとぎ汁"]      # ? 米のとぎ汁 typed F (a liquid of the recipe's own, not a seasoning); かぶるくらい: quantity
      - [heat, "C:medium"]          # 中火にかける
      - [parboil, "T:竹串", "S:20分"]   # ? the until-clause is a test: its tool attaches to the next task, its adverb すっと is not coded (rules 5, 11; webstyle6 NOTES 11)
      # 茹で上がったら restates the parboil just instructed (rule 13)
      - [wash, "A:水"]
      # ? ぬめりを落とす: 落とす is listed only as "into"; removing slime gives no task (webstyle6 NOTES 9)
    dropped: [comment, conditional] # a reason; 〜がない場合は…茹でても: an alternative
  - n: 3
    tasks:
      - [cut, "F:ぶりのアラ|ぶり"]
      - [add, "U:ボウル|ボール"]
      - [pour, "A:熱湯|湯"]         # 回しかける
      # 表面が白くなったら: a state
      - [transfer, "A:冷水|水"]     # 冷水に取る (webstyle6 NOTES 10); すぐに: not S
      - [wash, "S:丁寧に"]          # 洗い流す (rule 4); 血合い, うろこ: parts, not coded; fingertips are no tool
    dropped: [comment, comment]     # この霜降りのひと手間で…消えます; a guide and a warning (かけすぎると is hypothetical)
  - n: 4
    tasks:
      - [cut, "F:しょうが"]         # 皮つきのまま: no code
      - [cut]                       # ? 針しょうがにする: a needle cut (千切り) read as cut; 少量: quantity
      - [marinate, "A:水"]          # さらす
  - n: 5
    tasks:
      - [add, "E:鍋", "A:水", "A:酒"]   # Aの水と酒: the named members (webstyle6 NOTES 4)
      - [boil, "C:high"]            # 煮立てる
      - [boil]                      # アルコールを飛ばす; アルコール is not an ingredient, not coded
      - [add, "A:砂糖", "A:みりん"]
    dropped: [comment]              # a reason (〜と…なります)
  - n: 6
    tasks:
      - [add, "F:大根", "F:ぶり|ぶりのアラ", "F:しょうが"]   # 薄切りの: a cut noun, no task
      - [boil]                      # 再び煮立ったら: after another operation, a task (rule 13)
      - [skim, "S:丁寧に"]
  - n: 7
    tasks:
      - [cover]                     # ? 落としぶたをする as 蓋をする; the lid is not coded
      - [simmer, "C:medium", "S:10分"]   # 煮たら: the instruction itself
      - [add, "A:しょうゆ"]         # 半量: quantity
      - [simmer, "S:10分"]
    dropped: [comment]              # 〜のは…ためです: a reason; its 加える and 飛ばさない describe, negated
  - n: 8
    tasks:
      - [add, "A:しょうゆ"]         # 残りの: quantity
      - [cover]                     # 落としぶたを取る is 蓋を取る
      # ? すくっては: すくう (ladle) is not the listed skim sense here, no task
      - [pour, "F:煮汁"]            # かけながら; the recipe's own 煮汁 is F
      - [simmer]                    # 煮詰める; 照りが出るまで: a state
    dropped: [comment]              # ? a warning whose verbs (離れる, 傾ける, 集める, 仕上げる) have no row (webstyle6 NOTES 5)
  - n: 9
    tasks:
      - [heat_off]
      - [rest]                      # ? そのまま置き with no duration or place, read as leaving to rest; 味を含ませる has no row
    dropped: [comment]              # ? 時間があれば…温め直すと…いただけます: advice worded as a remark, not an instruction
  - n: 10
    tasks:
      - [transfer, "U:器", "F:大根", "F:ぶり|ぶりのアラ"]
      - [pour, "F:煮汁"]
      - [serve, "F:針しょうが|しょうが"]   # ? 天盛りにする read as トッピングする (rule 15)
    dropped: [conditional, comment] # 翌日に温め直すときは (an option, webstyle6 NOTES 6); a reason (強火にかけると is hypothetical)
  - n: 11
    excluded: comment               # an editorial line, 〜より転載 (rule 16)
