# cookware and verbs written in kana (なべ, わかす, ゆでる, ボール)
rule: "paper 2 database: cookware in kana"
recipe: |
  ゆで卵
  [ingredients]
  卵 2個
  [steps]
  1. なべに水を入れてわかし、卵をそっと入れる。
  2. 中火で8分ゆでる。
  3. ボールに水を入れて卵を冷やす。
expect:
  - n: 1
    tasks:
      - [add, "E:なべ|鍋", "A:水"]
      - [boil]
      - [add, "F:卵", "S:そっと"]
  - n: 2
    tasks:
      - [parboil, "C:medium", "S:8分"]
  - n: 3
    tasks:
      - [add, "U:ボール|ボウル", "A:水"]
      - [rest, "F:卵"]
