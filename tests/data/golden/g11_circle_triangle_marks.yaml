# ○ and ▲ leading marks; a sentence of only 好みで… is conditional
rule: "group marks ○ and ▲"
recipe: |
  きゅうりの酢の物
  [ingredients]
  きゅうり 1本
  ○酢 大さじ2
  ○砂糖 大さじ1
  ▲白ごま 適量
  [steps]
  1. きゅうりを薄い輪切りにする。
  2. ○を混ぜ合わせ、きゅうりを和える。
  3. 好みで▲をふる。
expect:
  - n: 1
    tasks:
      - [cut, "F:きゅうり"]
  - n: 2
    tasks:
      - [mix, "A:酢", "A:砂糖"]
      - [mix, "F:きゅうり"]
  - n: 3
    excluded: conditional
