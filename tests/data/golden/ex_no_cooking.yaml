# a sentence with no cooking in it is excluded as no-cooking
rule: "2 exclusion no-cooking"
recipe: |
  梅おにぎり
  [ingredients]
  ご飯 300g
  梅干し 2個
  [steps]
  1. おいしくなるように心を込めて祈る。
  2. ご飯に梅干しをのせ、三角に形を整える。
expect:
  - n: 1
    excluded: no-cooking
  - n: 2
    tasks:
      - [transfer, "F:ご飯", "F:梅干し"]
      - [shape]
