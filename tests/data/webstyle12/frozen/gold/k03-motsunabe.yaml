# Gold for k03-motsunabe.txt (webstyle12, writer k: here a 博多弁 food blogger; written and annotated blind from the
# spec; CC0-1.0). Recipe data, steps `1.`; group 【スープ】 ended by a blank line and named 「【スープ】の材料」.
id: k03-motsunabe
recipe: k03-motsunabe.txt
steps:
  - n: 1
    tasks:
      - [add, "U:ボウル", "F:もつ|牛もつ（小腸）"]
      - [knead, "A:塩"]               # ? 塩もみする read as 塩で揉む (knead)
      - [wash, "A:ぬるま湯|湯", "S:よう|よく"]   # ? よう: dialect よく, S
    dropped: [comment]
  - n: 2
    tasks:
      - [boil, "E:鍋", "A:湯"]        # 沸かす; たっぷり not S
      - [parboil, "F:もつ|牛もつ（小腸）", "S:1分"]   # 下茹でする; だけ: no code
      - [drain, "U:ザル"]             # ザルにあげる
    dropped: [comment]                # a warning
  - n: 3
    tasks:
      - [cut, "F:キャベツ"]           # a parallel construction with the verb elided (rule 4)
      - [cut, "F:ニラ"]               # 5cm長さ: a size
      - [cut, "F:ごぼう"]             # ささがきにする (webstyle11 a cut shape)
      - [marinate, "A:水"]            # さらしとく
      - [cut, "F:にんにく"]           # ? にんにくは薄切りや: a verbless sentence naming a cut (as puripuri-3 1 「大根：半月切り」)
  - n: 4
    tasks:
      - [add, "E:土鍋", "A:水", "A:和風だしの素", "A:醤油", "A:酒", "A:みりん", "A:鶏ガラスープの素"]   # 【スープ】の材料: the group's members
      - [heat, "C:medium"]
      - [boil]                        # 煮立てる
  - n: 5
    tasks:
      - [add, "F:ごぼう", "F:キャベツ", "F:もつ|牛もつ（小腸）"]   # 順に: a sequence; こんもり: not S (t04 9)
      - [transfer, "F:ニラ", "S:ドーンと"]   # ? 並べる; ドーンと: a mimetic adverb as S; 真ん中に: no code
      - [sprinkle, "F:にんにく", "A:鷹の爪"]   # 散らしたら…最高たい: an action kept; chilli typed A (section 1)
  - n: 6
    tasks:
      - [cover]                       # 蓋して
      - [simmer, "C:medium", "S:10分", "S:ぐつぐつ"]   # ? 煮込む; ぐつぐつ as S (webstyle11)
    dropped: [comment]                # くたっとしたら食べごろ: a remark
  - n: 7
    tasks:
      - [sprinkle, "F:白ごま"]        # ふる; 鍋ごとテーブルへ: a verbless clause (運ぶ), no task
    dropped: [comment]                # beer
  - n: 8
    tasks:
      - [add, "F:汁", "F:ちゃんぽん麺"]   # 残った汁に: 残る has no row; the recipe's own broth typed F, as destination (rule 5)
      - [simmer, "S:3分"]             # 出来上がり in the same sentence
    dropped: [comment]
