# Gold for c06-sanma-sumibi.txt (webstyle8, writer c: an outdoor/camp cook's blog; written and annotated blind from
# the spec; CC0-1.0). Steps are blocks numbered 「1.」, each line ends a sentence; charcoal grill (網 typed U).
id: c06-sanma-sumibi
recipe: c06-sanma-sumibi.txt
steps:
  - n: 1
    tasks:
      - [wash, "F:さんま", "A:流水|水", "S:さっと"]
      - [wipe, "T:ペーパー|キッチンペーパー"]   # paper that wipes is T (section 1)
      - [sprinkle, "A:塩"]            # 全体に: no code
      - [rest, "S:20分"]
  - n: 2
    excluded: comment                 # ? 火をおこす has no row (a verb outside section 3, webstyle7 NOTES 4); then a guide (〜くらいが焼きどき)
  - n: 3
    tasks:
      - [heat, "U:網", "S:よく"]
      - [transfer, "F:さんま"]        # 並べる
      - [bake, "C:medium", "S:5〜6分"]   # ? 強めの中火 read as medium (as 弱めの中火)
    dropped: [comment]                # 〜とくっつかない: advice (rule 8)
  - n: 4
    tasks:
      # 焼き目がついたら restates the bake just instructed (rules 2a, 13)
      - [flip, "T:トング", "S:そっと"]   # 裏返す
      - [bake, "S:4〜5分"]            # もう片面: a part
    dropped: [conditional]            # ? 炎が上がったら…逃がす: hangs on what is seen (webstyle7 NOTES 5)
  - n: 5
    tasks:
      - [grate, "F:大根"]
      - [drain, "S:軽く"]             # 水気を絞る
      - [cut, "F:すだち"]
  - n: 6
    tasks:
      - [transfer, "U:皿", "F:さんま"]
      - [serve, "F:大根おろし|大根", "F:すだち"]   # 添える; 大根おろし: the grated daikon
      - [pour, "F:大根おろし|大根", "A:しょうゆ"]   # 垂らす as たらす pour (webstyle7 NOTES 12); 大根おろしに: a food as destination; 食え: no task
