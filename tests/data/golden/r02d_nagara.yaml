# 〜ながら: ほぐしながら炒める gives mix then stir_fry, each with the codes of its clause
rule: "3a.2 nagara clause"
recipe: |
  そぼろ
  [ingredients]
  合いびき肉 200g
  [steps]
  1. フライパンに合いびき肉を入れ、ヘラでほぐしながら中火で炒める。
expect:
  - n: 1
    tasks:
      - [add, "E:フライパン", "F:合いびき肉"]
      - [mix, "T:ヘラ"]
      - [stir_fry, "C:medium"]
