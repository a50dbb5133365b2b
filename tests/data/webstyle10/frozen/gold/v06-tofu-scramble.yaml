# Gold for v06-tofu-scramble.json (webstyle10, writer v: an allergy-friendly recipe site by a dietitian; written and
# annotated blind from the spec; CC0-1.0). JSON-LD, recipeInstructions a list of plain strings.
id: v06-tofu-scramble
recipe: v06-tofu-scramble.json
steps:
  - n: 1
    excluded: comment                 # an introduction placed as the first instruction
  - n: 2
    tasks:
      - [wrap, "F:豆腐|木綿豆腐", "T:ペーパータオル"]
      - [transfer, "U:耐熱皿"]
      - [microwave, "E:電子レンジ", "S:2分"]
      - [drain]                       # ? 水切りする as 水を切る
  - n: 3
    tasks:
      - [cut, "F:玉ねぎ"]
      - [cut, "F:ほうれん草"]
  - n: 4
    tasks:
      - [heat, "A:植物油", "E:フライパン", "C:medium"]   # 油を熱したフライパン: its own object, a separate heat task (rule 5)
      - [stir_fry, "E:フライパン", "F:玉ねぎ"]   # the head noun also on the main verb's task (rule 12)
  - n: 5
    tasks:
      - [add, "F:ほうれん草"]         # 玉ねぎが透き通ったら: a state
      - [stir_fry, "S:さっと"]
  - n: 6
    tasks:
      - [crush, "F:豆腐|木綿豆腐"]    # ? くずす as 潰す (webstyle9 NOTES 11); the object written once, on the first task
      - [add]                         # 〜ながら (rule 2), text order
      - [mix, "T:木べら"]             # ほぐしながら; 細かく: not S
      - [stir_fry, "S:3分"]           # 水分を飛ばす has no row
  - n: 7
    tasks:
      - [sprinkle, "A:ターメリック", "A:塩", "A:こしょう"]   # ターメリック: a spice, A
      - [add, "F:豆乳"]
      - [mix]                         # 全体を: no code
  - n: 8
    tasks:
      - [transfer, "U:器"]            # 盛りつけたら; できあがり in the same sentence
  - n: 9
    excluded: conditional             # an alternative for some children (〜てもよいでしょう)
