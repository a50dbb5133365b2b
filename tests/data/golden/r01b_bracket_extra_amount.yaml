# (分量外) gives no code; たっぷり is a quantity, not S
rule: "3a.1 (分量外) aside"
recipe: |
  ペペロンチーノの下ごしらえ
  [ingredients]
  スパゲッティ 200g
  塩 小さじ1
  [steps]
  1. 鍋にたっぷりの湯を沸かし、塩（分量外）を入れる。
  2. スパゲッティを入れて8分茹でる。
expect:
  - n: 1
    tasks:
      - [boil, "E:鍋", "A:湯"]
      - [add, "A:塩"]
  - n: 2
    tasks:
      - [add, "F:スパゲッティ"]
      - [parboil, "S:8分"]
