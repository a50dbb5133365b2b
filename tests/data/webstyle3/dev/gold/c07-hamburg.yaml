# Gold for c07-hamburg.txt (batch A, written and annotated blind from the spec; CC0-1.0).
id: c07-hamburg
recipe: c07-hamburg.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:玉ねぎ"]
      - [add, "U:耐熱ボウル|ボウル"]
      - [cover, "U:ラップ"]  # ? wrap-cover idiom with the hang verb: cover, not pour (rule 15)
      - [microwave, "E:電子レンジ", "S:3分"]
      - [rest]
    dropped: [comment, comment, comment]  # the ポイント line; the food-processor remark (two sentences)
  - n: 2
    tasks:
      - [marinate, "F:パン粉", "F:牛乳"]  # soften verb not in the table; the bracketed alternative gives no codes (rule 1)
  - n: 3
    tasks:
      - [add, "U:ボウル|ボール", "F:ひき肉|合いびき肉", "A:塩"]
      - [knead, "S:よく"]  # knead-mix compound takes the first verb (rule 4); the sticky-until clause is a state
    dropped: [comment, comment, comment, comment]  # the kneading tip; cold-meat advice (two sentences); the quoted chat
  - n: 4
    tasks:
      - [add, "F:@3", "F:卵", "A:こしょう", "A:ナツメグ", "F:@1|玉ねぎ", "F:@2|パン粉"]  # a reference alone as destination is F:@3; each food named with a reference is one code (rule 10)
      - [mix]  # sequence word not S; until-uniform clause is a state
    dropped: [comment]  # ※ advice
  - n: 5
    tasks:
      - [cut, "F:タネ"]  # ? division into four with the make-into verb, taken as cut like the equal-parts division of puripuri-4
      - [spread, "A:サラダ油", "S:薄く"]  # thinness of a spread is degree (as puripuri-6), not the size of a cut; the aside gives no codes
      # squeeze-out-the-air verb not in the table: no task
      - [shape]  # ? make-into-an-oval verb taken as the listed shape-adjust verb (rule 15)
    dropped: [comment, comment, conditional]  # the smooth-surface tip; the indent tip; ※ if the mixture is loose... (conditional rather than comment, see NOTES)
  - n: 6
    tasks:
      - [heat, "E:フライパン", "A:サラダ油", "C:medium"]
      - [transfer, "F:@5"]  # line-up-in compound (rule 4)
      - [bake, "S:2〜3分"]  # the browned clause restates it (rule 2a)
      - [flip, "T:フライ返し", "S:そっと"]
    dropped: [comment, comment]  # do-not-touch advice and its reason
  - n: 7
    tasks:
      - [add, "A:水"]
      - [cover]
      - [bake, "C:low", "S:8分"]
    dropped: [not-procedure, conditional, comment]  # done-when line as puripuri-6 step 4; if the juice is red...; the glass-lid remark
  - n: 8
    tasks:
      - [transfer, "F:ハンバーグ", "U:皿"]
    dropped: [comment]  # the covering advice is worded with 〜とよい (rule 8)
  - n: 9
    tasks:
      - [wipe, "E:フライパン", "F:@7", "T:キッチンペーパー"]  # container with a reference (rule 10); the removed fat is not coded (rule 6)
      - [add, "A:ケチャップ", "A:中濃ソース", "A:赤ワイン", "A:バター"]  # group ●
      - [heat, "C:medium"]
      - [mix]
      - [simmer, "S:1〜2分"]
      - [heat_off]  # thickening clause is a state
    dropped: [not-procedure, conditional, conditional, comment]  # step title fused by a half-width space; two-sentence alternative without wine; the explanation
  - n: 10
    tasks:
      - [cut, "F:にんじん"]
      - [trim, "F:いんげん"]
      - [cut]
      - [boil, "E:鍋", "A:湯"]
      - [add, "A:塩"]  # the bracketed aside gives no codes
      - [parboil, "F:にんじん", "S:4分"]  # parallel construction with an elided verb: one task per food (rule 4)
      - [parboil, "F:いんげん", "S:2分"]
      - [drain, "U:ザル"]
    dropped: [not-procedure, comment]  # step title fused by a half-width space; the alternative-vegetables remark
  - n: 11
    tasks:
      - [transfer, "U:器", "F:ハンバーグ"]
      - [pour, "F:ソース"]  # the sauce made in step 9 is an intermediate product (F); quantity word not S
      - [serve, "F:にんじん", "F:いんげん"]
    dropped: [comment, comment, comment, comment, comment, comment, comment, comment, comment, reference]  # quoted chat (one sentence); the failure story (two); thanks; quoted report; ＊ tips (the freezing tip is two sentences, after-the-fact advice); pointer with a link
