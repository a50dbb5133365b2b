# a short heading that the step then carries out is a sentence dropped as not-procedure
rule: "3a.9 step titles"
recipe: |
  ポテトサラダ
  [ingredients]
  じゃがいも 3個
  マヨネーズ 大さじ3
  [steps]
  1. じゃがいもを茹でる
  鍋にじゃがいもと水を入れ、中火で15分ほど茹でる。

  2. じゃがいもをつぶす
  熱いうちにヘラでつぶし、マヨネーズを加えて混ぜる。
expect:
  - n: 1
    tasks:
      - [add, "E:鍋", "F:じゃがいも", "A:水"]
      - [parboil, "C:medium", "S:15分"]
    dropped: [not-procedure]
  - n: 2
    tasks:
      - [crush, "T:ヘラ"]
      - [add, "A:マヨネーズ"]
      - [mix]
    dropped: [not-procedure]
