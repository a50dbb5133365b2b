# 一晩置く: 置く with a duration is rest, and 一晩 is a duration (S)
rule: "3a.11 oku with a duration word"
recipe: |
  から揚げの下味
  [ingredients]
  鶏もも肉 1枚
  醤油 大さじ2
  酒 大さじ1
  [steps]
  1. 鶏もも肉を一口大に切り、ボウルに入れる。
  2. 醤油と酒を加えてよく揉み込む。
  3. 保存容器に移して蓋をし、一晩置く。
expect:
  - n: 1
    tasks:
      - [cut, "F:鶏もも肉"]
      - [add, "U:ボウル"]
  - n: 2
    tasks:
      - [add, "A:醤油", "A:酒"]
      - [knead, "S:よく"]
  - n: 3
    tasks:
      - [transfer, "U:保存容器|タッパー"]
      - [cover]
      - [rest, "S:一晩"]
