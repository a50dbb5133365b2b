# heat ids: 弱めの中火 is medium, 強火にする is [heat, C:high], 火を弱める has no heat word, とろ火 is simmer, 火から下ろす is heat_off
rule: "3 heat levels"
recipe: |
  鶏の醤油煮
  [ingredients]
  鶏もも肉 1枚
  水 300ml
  醤油 大さじ2
  [steps]
  1. フライパンで鶏もも肉を弱めの中火で5分焼く。
  2. 水と醤油を加えて強火にし、煮立ったら火を弱める。
  3. とろ火で20分煮込み、火から下ろす。
expect:
  - n: 1
    tasks:
      - [bake, "E:フライパン", "F:鶏もも肉", "C:medium", "S:5分"]
  - n: 2
    tasks:
      - [add, "A:水", "A:醤油"]
      - [heat, "C:high"]
      - [boil]
      - [heat]
  - n: 3
    tasks:
      - [simmer, "C:simmer", "S:20分"]
      - [heat_off]
