# Gold for h02-hotcake.txt (webstyle11, writer h: a children's hiragana recipe; written and annotated blind from the
# spec; CC0-1.0). Units in hiragana (2ふん); exclamations.
id: h02-hotcake
recipe: h02-hotcake.txt
steps:
  - n: 1
    tasks:
      - [add, "U:ボウル", "F:たまご|卵", "F:ぎゅうにゅう|牛乳"]
      - [mix, "T:あわだてき|泡立て器"]
  - n: 2
    tasks:
      - [add, "F:ホットケーキミックス"]
      - [mix, "S:さっくり"]
    dropped: [comment]                # reassurance
  - n: 3
    tasks:
      - [heat, "E:フライパン", "C:low"]   # よわびで あたためる
      - [spread, "T:キッチンペーパー", "A:あぶら|サラダあぶら|サラダ油"]   # ぬる; うすく: not S
  - n: 4
    tasks:
      - [pour, "T:おたま|お玉", "F:きじ|生地"]   # ながしいれる; まんなかに: no code
  - n: 5
    tasks:
      - [flip, "T:フライがえし|フライ返し", "S:えいっと"]   # ? えいっと (a heave) as S like 一気に; あなが あいてきたら: a state
  - n: 6
    tasks:
      - [cover]
      - [bake, "S:2ふん|2分"]
  - n: 7
    tasks:
      - [transfer, "U:おさら|皿"]     # のせる
      - [transfer, "A:バター", "A:はちみつ"]   # ? のせたら: a temporal clause of a listed verb (rule 3) before できあがり; honey placed, not poured
  - n: 8
    excluded: comment                 # a ※ warning
