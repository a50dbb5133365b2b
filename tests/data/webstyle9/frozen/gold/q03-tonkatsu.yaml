# Gold for q03-tonkatsu.json (webstyle9, writer q: a Q&A forum answer describing a procedure in prose; written and
# annotated blind from the spec; CC0-1.0). JSON-LD, recipeInstructions ONE string with newlines, no numbers: each
# non-empty line one step, numbered from 1 (webstyle8 NOTES 1).
id: q03-tonkatsu
recipe: q03-tonkatsu.json
steps:
  - n: 1
    tasks:
      - [cut, "F:豚肉|豚ロース肉|豚ロース肉（とんかつ用）", "T:包丁"]   # 筋を切る: a cut (切る), not a trim; 数か所: a quantity
    dropped: [comment]                # a reason
  - n: 2
    tasks:
      # ? 肉たたきかめん棒で軽くたたく: たたく has no row (webstyle8's 包丁でたたく was a cut; here a mallet flattens); 軽く uncoded
      - [shape]                       # 形を整える; 手で元の: no code
  - n: 3
    tasks:
      - [sprinkle, "A:塩", "A:こしょう"]   # 両面に: no code
  - n: 4
    tasks:
      - [sprinkle, "F:薄力粉"]        # まぶす
      # ? はたいて落とす: はたく has no row, 落とす (into) not this sense: no task
    dropped: [comment]                # a diagnosis
  - n: 5
    tasks:
      - [marinate, "F:溶き卵|卵"]     # くぐらせる; 溶き卵に: a food as destination (rule 5)
      - [sprinkle, "F:パン粉", "S:しっかり"]   # ? つける (coating) read as まぶす (rule 15); 押さえるように: no row
  - n: 6
    tasks:
      - [heat, "A:揚げ油", "S:170度"]
      - [add, "F:肉|豚ロース肉", "S:静かに"]
    dropped: [comment]                # an opinion (個人的には…触らない)
  - n: 7
    tasks:
      - [flip]                        # 返す; 途中で一度: not S
      - [deep_fry, "S:5~6分"]         # 全部で: no code; きつね色になるまで: a state
  - n: 8
    tasks:
      - [transfer, "U:網"]            # のせる
      - [rest, "S:3分"]               # 休ませる; ほど dropped
      - [heat]                        # 火を通す; 余熱で: no code (webstyle8 NOTES 17)
      - [cut]                         # the second sentence; 食べやすく: not S
  - n: 9
    tasks:
      - [transfer, "F:キャベツ"]      # ? 盛り付ける; せん切りキャベツと一緒に: the food it is served with, coded
      - [pour, "A:ソース|とんかつソース"]   # かける; どうぞ: no code
  - n: 10
    excluded: conditional             # ? 厚い肉なら…というのもよく聞きますが: an alternative heard from others, and the answerer's experience
