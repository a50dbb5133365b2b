# Gold for c08-sakefoil.txt (batch A, written and annotated blind from the spec; CC0-1.0).
id: c08-sakefoil
recipe: c08-sakefoil.txt
steps:
  - n: 1
    tasks:
      - [sprinkle, "F:鮭|生鮭", "A:塩"]
      - [rest, "S:10分"]  # put-aside verb with a duration (rule 11)
      - [wipe, "T:キッチンペーパー"]  # the moisture that wipe removes is not coded (rule 6)
  - n: 2
    tasks:
      - [cut, "F:しめじ"]  # cut-off compound (rule 4); the base part is not coded
      - [mix]  # the loosen verb is listed under mix
      - [trim, "F:しいたけ"]  # ? stem removal: trim sense (rule 15); the stem is not coded
      - [cut]
      - [cut, "F:玉ねぎ"]
  - n: 3
    tasks:
      - [cut, "U:アルミホイル"]
      - [transfer]  # spread out
      - [transfer, "F:玉ねぎ"]  # lay (things)
      - [transfer, "F:鮭|生鮭"]
  - n: 4
    tasks:
      - [sprinkle, "F:鮭|生鮭", "F:きのこ"]  # a food named as a destination is an F code (rule 5); the collective noun is one code as written
      - [sprinkle, "A:酒"]
      - [sprinkle, "A:こしょう"]  # ? pepper + do, taken as the sprinkle verb (rule 15)
      - [transfer, "A:バター"]
  - n: 5
    tasks:
      - [wrap, "U:ホイル|アルミホイル", "S:しっかり"]  # codes of the close-the-opening clause (verb not in the table) attach to the next task (rule 5)
      - [bake, "E:オーブントースター|トースター", "S:15分"]
    dropped: [conditional, comment]  # ※ alternative for a frying pan; remark
  - n: 6
    tasks:
      - [pour, "U:ホイル|アルミホイル", "A:ポン酢"]  # open verb not in the table: its foil attaches to the next task (rule 5)
      - [serve, "F:レモン"]
    dropped: [comment]
