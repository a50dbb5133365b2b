# Gold for k01-okonomiyaki.txt (webstyle12, writer k: a 関西弁 food blogger; written and annotated blind from the spec;
# CC0-1.0). Recipe data, steps `1.`; dialect verb forms (切っといて, むいて, ひいて, 使うて, 蓋して) read as their
# dictionary forms.
id: k01-okonomiyaki
recipe: k01-okonomiyaki.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:キャベツ"]           # 粗みじんに切っといて (〜ておく)
    dropped: [comment]
  - n: 2
    tasks:
      - [peel, "F:長いも"]            # 皮むいて
      - [grate]                       # すりおろしとく
    dropped: [comment]                # ? これ入れたら…: a hypothetical 入れる giving a reason, not an instruction
  - n: 3
    tasks:
      - [add, "U:ボウル", "F:小麦粉|小麦粉（薄力粉）", "A:だし"]
      - [mix, "T:泡立て器", "S:しっかり"]   # ダマがないように: a purpose
  - n: 4
    tasks:
      - [add, "F:長いも", "F:卵"]     # そこに: no code
      - [mix, "S:ざっと"]             # ? ざっと as S (manner, like さっと)
      - [add, "F:キャベツ", "F:天かす", "F:紅しょうが"]
      - [mix, "S:さっくり"]           # ? 空気を入れるように: a simile, no add (webstyle11 白身を切るように); 〜たらええねん: the instruction
    dropped: [comment]                # a warning
  - n: 5
    tasks:
      - [add, "E:フライパン", "A:サラダ油"]   # 油ひいて
      - [heat, "C:medium", "S:しっかり"]   # 熱したら: the instructed heat
      - [pour, "F:生地"]              # 流す; 半分: a quantity; 丸く: a shape
      - [shape]                       # 形を整える; 厚さ2cm: a size
  - n: 6
    tasks:
      - [transfer, "F:豚バラ|豚バラ薄切り肉"]   # 並べる; 3枚: a quantity
      - [bake, "S:ジュワ〜っと", "S:4分"]   # ? 音させながら has no row: its mimetic attaches to the bake (rule 5), as webstyle11's onomatopoeia
    dropped: [comment]                # a negated warning
  - n: 7
    tasks:
      - [flip, "T:フライ返し", "S:一気に"]   # 使うて has no row: its tool attaches (rule 5); 2本: a quantity
    dropped: [comment]
  - n: 8
    tasks:
      - [cover]                       # 蓋して
      - [bake, "C:low", "S:5分"]      # 蒸し焼きにする
      - [flip]                        # もう一回: not S (a sequence word)
      - [bake, "S:2分"]               # カリッとなるまで: a state; 焼き上がりや in the same sentence
  - n: 9
    tasks:
      - [transfer, "U:皿"]            # 移す
      - [spread, "A:ソース|お好みソース"]   # 塗る
      - [pour, "A:マヨ|マヨネーズ"]   # かける
      - [sprinkle, "F:かつお節", "F:青のり", "S:ぱらっと"]   # ? ぱらっと as S (webstyle11 ぱらぱら); 完成！ in the same sentence
  - n: 10
    excluded: comment                 # beer talk; a sign-off
