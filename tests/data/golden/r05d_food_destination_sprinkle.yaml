# 鮭に塩をふる: the destination food is an F code; what wipe removes (水気) is not coded
rule: "3a.5 food as destination (sprinkle on)"
recipe: |
  鮭の塩焼きの下ごしらえ
  [ingredients]
  鮭 2切れ
  塩 少々
  [steps]
  1. 鮭に塩をふって10分置く。
  2. 出てきた水気を拭き取る。
expect:
  - n: 1
    tasks:
      - [sprinkle, "F:鮭", "A:塩"]
      - [rest, "S:10分"]                            # 置く with a duration (rule 11)
  - n: 2
    tasks:
      - [wipe]                                      # 出てくる is not in the table; 水気 is not coded (rule 6)
