# a verb not in the table (刺す) and a state clause give no task; the T word attaches to the next task, the food is not coded
rule: "3a.2b verb not in the table"
recipe: |
  粉ふきいもの下ごしらえ
  [ingredients]
  じゃがいも 3個
  [steps]
  1. 鍋にじゃがいもと水を入れ、中火で茹でる。
  2. じゃがいもに菜箸を刺して、すっと通ったら湯を切る。
expect:
  - n: 1
    tasks:
      - [add, "E:鍋", "F:じゃがいも", "A:水"]
      - [parboil, "C:medium"]
  - n: 2
    tasks:
      - [drain, "T:菜箸"]
