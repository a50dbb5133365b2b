# （１）のボウル is the container's own code plus F:@1; steps numbered (1), (2)
rule: "3a.10 reference naming a container"
recipe: |
  スポンジ生地
  [ingredients]
  卵 2個
  砂糖 60g
  薄力粉 60g
  [steps]
  (1) ボウルに卵と砂糖を入れ、泡立て器で白っぽくなるまで混ぜる。
  (2) （１）のボウルに薄力粉を加え、ヘラで混ぜる。
expect:
  - n: 1
    tasks:
      - [add, "U:ボウル", "F:卵", "A:砂糖"]
      - [mix, "T:泡立て器"]                       # 白っぽくなるまで is a state clause
  - n: 2
    tasks:
      - [add, "U:ボウル", "F:@1", "F:薄力粉"]
      - [mix, "T:ヘラ"]
