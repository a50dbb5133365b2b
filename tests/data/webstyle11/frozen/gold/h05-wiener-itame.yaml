# Gold for h05-wiener-itame.txt (webstyle11, writer h: a children's hiragana recipe; written and annotated blind from
# the spec; CC0-1.0). A ★ note as the last step.
id: h05-wiener-itame
recipe: h05-wiener-itame.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:ピーマン"]           # たてに はんぶんに: a shape, not S
      - [trim]                        # たねと へたを とる (the parts removed not coded, as puripuri-1 1)
  - n: 2
    tasks:
      - [cut, "F:ピーマン", "F:たまねぎ|玉ねぎ"]   # ほそく: not S
      - [cut, "F:ウインナー"]         # ななめに: not S
  - n: 3
    tasks:
      - [add, "E:フライパン", "A:あぶら|サラダあぶら|サラダ油"]   # あぶらを ひく
      - [stir_fry, "C:medium", "F:たまねぎ|玉ねぎ"]
  - n: 4
    tasks:
      - [add, "F:ウインナー", "F:ピーマン"]   # しんなり したら: a state
      - [stir_fry, "S:2ふん|2分"]
  - n: 5
    tasks:
      - [heat_off]                    # ひを とめる; いったん: not S
      - [add, "A:ケチャップ"]
      - [mix, "C:medium", "S:さっと"] # からめる; また: not S
  - n: 6
    tasks:
      - [transfer, "U:おさら|皿"]     # もりつけたら (rule 3) before できあがり
    dropped: [comment]                # eating
  - n: 7
    excluded: comment                 # a ★ note: an alternative that tastes good (〜でも おいしいよ)
