# particles decide roles, not word order: the same sentence reordered gives the same task
rule: "particles decide roles (objects first)"
recipe: |
  ホットケーキの生地
  [ingredients]
  ホットケーキミックス 150g
  水 100ml
  [steps]
  1. 水とHMを泡立て器でよく混ぜる。
expect:
  - n: 1
    tasks:
      - [mix, "A:水", "F:HM|ホットケーキミックス", "T:泡立て器", "S:よく"]
