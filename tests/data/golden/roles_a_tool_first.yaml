# particles decide roles, not word order: tool first
rule: "particles decide roles (tool first)"
recipe: |
  ホットケーキの生地
  [ingredients]
  ホットケーキミックス 150g
  水 100ml
  [steps]
  1. 泡立て器で水とHMをよく混ぜる。
expect:
  - n: 1
    tasks:
      - [mix, "T:泡立て器", "A:水", "F:HM|ホットケーキミックス", "S:よく"]
