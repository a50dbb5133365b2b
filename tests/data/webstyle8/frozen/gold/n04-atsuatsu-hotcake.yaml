# Gold for n04-atsuatsu-hotcake.txt (webstyle8, writer n: an SNS post turned recipe; written and annotated blind from
# the spec; CC0-1.0). Steps are blocks numbered 「①」 with no space; step ① is one run-on sentence (300 characters
# of one breath, no 。); a pancake in other words than the paper's.
id: n04-atsuatsu-hotcake
recipe: n04-atsuatsu-hotcake.txt
steps:
  - n: 1
    tasks:
      - [add, "U:ボウル|ボール", "F:卵", "F:牛乳", "A:マヨ|マヨネーズ"]
      - [mix, "S:ぐるぐる"]           # ぐるぐる S (webstyle7 NOTES 16)
      - [add, "F:HM|ホットケーキミックス"]
      - [mix, "S:さっくり"]           # 粉っぽさがなくなるまで: a state; （混ぜすぎ注意⚠️）: an aside
      - [transfer, "E:フライパン", "U:ぬれ布巾|布巾|ふきん"]   # ? のせる; a wet cloth under the pan typed U (it is neither wiping nor held)
      - [rest]                        # 冷ます; 一回: not S
      - [heat, "C:low"]               # ? ごく弱火にかける read as low
      - [pour, "F:生地"]              # 流す; ? お玉1杯分: a measure, not a tool (webstyle7 NOTES 15); 高めの位置から: no code
  - n: 2
    tasks:
      # 表面にぷつぷつ穴があいてきたら: a state
      - [flip, "T:フライ返し", "S:えいっと"]   # ? えいっと as a manner adverb (as 一気に)
      - [cover]
      - [bake, "C:low", "S:3分"]
  - n: 3
    tasks:
      - [bake, "F:生地"]              # the second line; 同じように, 残りの: no code
    dropped: [no-cooking]             # the skewer check (webstyle7 NOTES 6)
  - n: 4
    tasks:
      - [transfer, "U:皿|お皿"]       # 重ねる
      - [transfer, "A:バター"]        # のせる
      - [pour, "A:メープル|メープルシロップ"]   # ? たらーり: the onomatopoeia of たらす with the verb left out (webstyle7 NOTES 12); a syrup is A
    dropped: [comment]                # a question to the followers
