# Gold for n01-bakusoku-oyakodon.txt (webstyle8, writer n: an SNS post turned recipe; written and annotated blind
# from the spec; CC0-1.0). Steps are blocks; line breaks inside a sentence still end it (rule 1); emoji do not
# (webstyle7 NOTES 2); microwave only.
id: n01-bakusoku-oyakodon
recipe: n01-bakusoku-oyakodon.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:鶏肉|鶏もも肉"]      # ひと口大, verb elided (rule 4)
      - [cut, "F:玉ねぎ"]
      - [add, "U:耐熱ボウル|ボウル", "A:めんつゆ|めんつゆ（3倍濃縮）", "A:水", "A:砂糖"]   # the second line; 深めの, 全部: no code
  - n: 2
    tasks:
      - [cover, "U:ラップ", "S:ふんわり"]   # ラップする as ラップをする
      - [microwave, "S:3分"]          # ? チン alone (webstyle7 NOTES 17); 600W: not S
      - [transfer]                    # 取り出す; ? 一回 here "for a moment", a sequence word like 一度, not S
      - [mix]
      - [mix, "F:卵"]                 # 溶いた: a relative clause (rule 12)
      - [pour, "F:卵"]                # 回し入れる
      - [microwave, "S:1分半"]        # ラップなしで: negated; さらに: sequence word
  - n: 3
    dropped: [comment, conditional]   # a guide (〜たらOK); 固まってなかったら…追加してね (追加する has no row either)
  - n: 4
    tasks:
      - [transfer, "F:ごはん"]        # のっける (rule 15); ごはんに: a food as destination
      - [sprinkle, "F:小ねぎ"]        # 散らす; an option only in the ingredient list, the sentence is plain
    dropped: [comment, comment, comment, comment]   # a remark; two questions (？ ends each); a request to the followers
