# announcing the dish (…を作ります) and 完成です！ are not-procedure, even with cooking words (バター, 醤油, 炒め) in them
rule: "2 exclusion not-procedure"
recipe: |
  きのこのバター醤油炒め
  [ingredients]
  しめじ 1パック
  バター 10g
  醤油 小さじ2
  [steps]
  1. きのこのバター醤油炒めを作ります。
  2. しめじは石づきを取ってほぐす。
  3. フライパンにバターを溶かし、しめじを炒めて醤油を回しかける。
  4. 完成です！
expect:
  - n: 1
    excluded: not-procedure
  - n: 2
    tasks:
      - [trim, "F:しめじ"]
      - [mix]                                       # ほぐす is mix
  - n: 3
    tasks:
      - [dissolve, "E:フライパン", "A:バター"]
      - [stir_fry, "F:しめじ"]
      - [pour, "A:醤油"]
  - n: 4
    excluded: not-procedure
