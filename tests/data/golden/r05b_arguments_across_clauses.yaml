# arguments on the right task: a food coordinated before a measuring clause (大根とかぶるくらいの水), a list of
# objects of a relative clause (酢、しょうゆを合わせたたれ), an adverb of an action in no table moving on with its
# tool (ヘラでぎゅっと押しつけながら焼く), a comparison naming no cookware (フライパンより大きい皿), two removal idioms
# for one drain, and the subject of a state clause as the object of the next verb (アクが出たら取る)
rule: "3a.2b/3a.5 codes attach to the task they belong to"
recipe: |
  大根とちくわの煮物
  [ingredients]
  大根 1/3本
  ちくわ 2本
  水 適量
  酢 大さじ1
  しょうゆ 大さじ1
  [steps]
  1. 鍋に大根とかぶるくらいの水を入れて火にかける。アクが出たら取る。
  2. ちくわはザルにあげてしっかり水気を切る。
  3. ちくわを並べ、ヘラでぎゅっと押しつけながら2分焼く。
  4. フライパンよりひと回り大きい皿にのせる。
  5. 酢、しょうゆを合わせたたれを添える。
expect:
  - n: 1
    tasks:
      - [add, "E:鍋", "F:大根", "A:水"]
      - [heat]
      - [skim]
  - n: 2
    tasks:
      - [drain, "F:ちくわ", "U:ザル", "S:しっかり"]
  - n: 3
    tasks:
      - [transfer, "F:ちくわ"]
      - [bake, "T:ヘラ", "S:ぎゅっと", "S:2分"]
  - n: 4
    tasks:
      - [transfer, "U:皿"]
  - n: 5
    tasks:
      - [mix, "A:酢", "A:しょうゆ", "F:たれ"]
      - [serve, "F:たれ"]
