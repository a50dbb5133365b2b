# 注ぎ入れる / 流し入れる take the first verb: pour
rule: "3a.4 sosogi/nagashi-ireru compound"
recipe: |
  クレープ
  [ingredients]
  薄力粉 100g
  卵 1個
  牛乳 200ml
  バター 10g
  [steps]
  1. ボウルに薄力粉と卵を入れて泡立て器で混ぜ、牛乳を少しずつ注ぎ入れる。
  2. 熱したフライパンにバターを溶かし、お玉で生地を流し入れる。
expect:
  - n: 1
    tasks:
      - [add, "U:ボウル", "F:薄力粉", "F:卵"]
      - [mix, "T:泡立て器"]
      - [pour, "F:牛乳", "S:少しずつ"]
  - n: 2
    tasks:
      - [dissolve, "C:heated", "E:フライパン", "A:バター"]
      - [pour, "T:お玉", "F:生地"]
