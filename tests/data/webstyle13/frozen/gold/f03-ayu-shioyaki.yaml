# Gold for f03-ayu-shioyaki.txt (webstyle13, writer f: an angler's / hunter's blog; written and annotated blind from the
# spec; CC0-1.0). Recipe data, steps ①…⑨.
id: f03-ayu-shioyaki
recipe: f03-ayu-shioyaki.txt
steps:
  - n: 1
    tasks:
      - [wash, "F:鮎", "A:水", "S:さっと"]   # ? こする has no row and 落とす of slime is no add (webstyle12 NOTES 13); their 塩 is not carried (rule 5 carries E/U/T/C/S only)
  - n: 2
    tasks:
      - [wipe, "S:軽く", "T:キッチンペーパー"]   # ? しごく and 出す have no row: their 軽く attaches to the next task (rule 5)
  - n: 3
    tasks:
      - [sprinkle, "A:化粧塩|化粧塩（粗塩）"]   # ? 焼く直前に: a prospective time phrase, not an instruction to bake now (no task, NOTES 19); 尾びれと背びれに: parts, not coded; たっぷり: not S
      - [sprinkle, "A:塩"]            # 振る; 全体に: no code
    dropped: [comment]                # a reason
  - n: 4
    tasks:
      - [heat, "E:魚焼きグリル", "C:preheat", "S:3分"]   # ? a fish grill typed E
  - n: 5
    tasks:
      - [transfer, "U:網"]            # ? 並べる; 網 typed U (webstyle12 NOTES 21)
      - [bake, "C:medium", "S:7分"]   # ? 強めの中火 as medium (webstyle12 NOTES 20)
  - n: 6
    tasks:
      - [flip]                        # 裏返す
      - [bake, "S:5分"]               # パリッとしたら: a state
      - [transfer]                    # 取り出す
  - n: 7
    tasks:
      - [transfer, "U:皿"]
      - [serve, "A:たで酢"]           # ? たで酢 typed A (a vinegar sauce)
  - n: 8
    excluded: comment                 # how to eat it
  - n: 9
    excluded: comment                 # boasting
