# a bracketed alternative ((なければ…), (または…)) gives no codes; the food outside it does
rule: "3a.1 bracketed alternative or aside"
recipe: |
  鶏肉のバターソテー
  [ingredients]
  鶏もも肉 1枚
  塩 少々
  バター 10g
  [steps]
  1. 鶏もも肉に塩（なければ塩こしょう）をふる。
  2. フライパンにバター（またはサラダ油）を入れ、中火で焼く。
expect:
  - n: 1
    tasks:
      - [sprinkle, "F:鶏もも肉", "A:塩"]          # the food named as destination is an F code (rule 5)
  - n: 2
    tasks:
      - [add, "E:フライパン", "A:バター"]         # no A:サラダ油 from the bracket
      - [bake, "C:medium"]
