# not S: sequence words (まず, さらに), quantities (たっぷり, 少々) and power (1000W)
rule: "3a.7 not S: quantities, sequence words, power"
recipe: |
  シュガートースト
  [ingredients]
  食パン 1枚
  バター 10g
  砂糖 小さじ1
  [steps]
  1. まず食パンにバターをたっぷり塗る。
  2. さらに砂糖を少々ふる。
  3. 1000Wのトースターで3分焼く。
expect:
  - n: 1
    tasks:
      - [spread, "F:食パン", "A:バター"]
  - n: 2
    tasks:
      - [sprinkle, "A:砂糖"]
  - n: 3
    tasks:
      - [bake, "E:トースター", "S:3分"]
