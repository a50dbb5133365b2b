# Gold for q01-buri-daikon.txt (webstyle9, writer q: a Q&A forum answer describing a procedure in prose; written
# and annotated blind from the spec; CC0-1.0). Steps as unnumbered blank-line blocks (numbered from 1); the question
# and the answer's opening line are description.
id: q01-buri-daikon
recipe: q01-buri-daikon.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:大根"]               # 半月切り; 2cm厚さ: a size
      - [peel]                        # 皮は厚めにむく; 厚めに: not S
    dropped: [comment]                # ? 私はここで面取りまでしちゃいます: the answerer's own habit, not an instruction
  - n: 2
    tasks:
      - [parboil, "F:大根", "A:米のとぎ汁|とぎ汁", "S:15分"]   # ? 米のとぎ汁 typed A (a liquid used as water); ほど dropped
    dropped: [conditional]            # とぎ汁がなければ…でも大丈夫: an alternative
  - n: 3
    tasks:
      - [pour, "F:ぶり|ぶりのあら", "A:熱湯|湯", "S:さっと"]   # かける; ぶりは: the topic on the first task
      - [transfer, "A:冷水|水"]       # 冷水にとる (取る into something)
      - [wash]                        # 洗い流す (rule 4); うろこや血合い: what is removed, not ingredients
    dropped: [comment]                # a reason and a plea (省かない: negated)
  - n: 4
    tasks:
      - [add, "E:鍋", "A:水", "A:酒", "A:砂糖"]
      - [boil]                        # 煮立てる
      - [add, "F:ぶり|ぶりのあら", "F:大根"]
      - [cover]                       # 落としぶたをする
      - [simmer, "C:medium", "S:10分"]
  - n: 5
    tasks:
      - [add, "A:しょうゆ", "A:みりん"]
      - [simmer, "S:15分"]            # さらに: not S; 煮汁が半分くらいになるまで: a state
      # ? すくう has no row: its T and S words attach to the next task (rule 5), its food (煮汁) not coded (rule 2b)
      - [pour, "T:お玉", "S:ときどき|時々"]   # かける; 全体に: no code
  - n: 6
    tasks:
      - [heat_off]
      - [rest, "S:30分"]              # 置く with a duration (rule 11); そのまま: no code
    dropped: [comment]                # a reason, and 温め直せば…: a hypothetical
  - n: 7
    tasks:
      - [transfer, "U:器"]            # 盛る
      - [transfer, "F:針しょうが|しょうが（針しょうが用）"]   # のせる; 好みで: an optional clause in a sentence with another action, kept (rule 8)
    dropped: [comment]                # the answerer's diagnosis
