# 煮立ったら is boil; 中火にかける is heat with C:medium (not pour); アク is not coded
rule: "3a.3 temporal clause nitatsu"
recipe: |
  大根の煮物
  [ingredients]
  大根 1/3本
  だし 400ml
  醤油 大さじ1
  みりん 大さじ1
  [steps]
  1. 鍋にだしと大根を入れて中火にかける。
  2. 煮立ったらアクを取り、弱火で20分煮る。
  3. 醤油とみりんを加え、さらに10分煮る。
expect:
  - n: 1
    tasks:
      - [add, "E:鍋", "A:だし", "F:大根"]
      - [heat, "C:medium"]
  - n: 2
    tasks:
      - [boil]
      - [skim]
      - [simmer, "C:low", "S:20分"]
  - n: 3
    tasks:
      - [add, "A:醤油", "A:みりん"]
      - [simmer, "S:10分"]                        # さらに is a sequence word, not S
