# Gold for o04-korokke.txt (webstyle11, writer o: a transcription of a Showa cookbook; written and annotated blind from
# the spec; CC0-1.0). Blocks separated by blank lines; a page's running head (「三六　　揚物の部」) breaks step 4's
# sentence across lines; a pointer to an earlier chapter.
id: o04-korokke
recipe: o04-korokke.txt
steps:
  - n: 1
    tasks:
      - [wash, "F:馬鈴薯|じゃがいも", "S:よく"]
      - [parboil]                     # 茹でゝ; 皮のまゝ: no row; 柔かくなる迄: a state
      - [peel]                        # 皮を剥く; 熱いうちに: no code
      - [drain, "U:裏漉し器"]         # ? 漉す; one of two alternatives joined by か, both coded; 裏漉し器 typed U like ザル
      - [crush, "T:擂粉木|すりこぎ"]  # ? the other alternative; 置く an auxiliary
  - n: 2
    tasks:
      - [cut, "F:玉葱|玉ねぎ"]        # 微塵に刻む
      - [dissolve, "E:フライ鍋|フライパン", "A:バタ|バター"]   # ? フライ鍋 (an old word for a frying pan) typed E
      - [stir_fry, "F:玉葱|玉ねぎ", "F:挽肉|ひき肉"]
      - [season, "A:塩胡椒|塩こしょう"]   # ? 味をつける read as 味付けする (rule 15)
  - n: 3
    tasks:
      - [mix, "F:馬鈴薯|じゃがいも"]  # 混ぜ合はせる; これ: a pronoun, not coded; 馬鈴薯に: a food as destination
      - [shape]                       # まとめる; 分ける has no row; 小判形に: a shape
    dropped: [comment]                # a tip (〜と扱ひ易い)
  - n: 4
    tasks:
      - [sprinkle, "F:メリケン粉|小麦粉"]   # まぶす
      - [marinate, "F:溶卵|卵"]       # くゞらせる (くぐらせる); 溶卵に: a destination
      - [shape]                       # 形を整へる; ? パン粉をつける: つける (coat) has no row
    dropped: [comment]                # ? the running head 「三六　揚物の部」 on its own line (an editorial line)
  - n: 5
    tasks:
      - [heat, "A:揚油", "S:百八十度|180度"]   # 熱する; 位: not coded
      - [add]                         # 入れる; 二つ三つづゝ: a quantity
      - [deep_fry]                    # 狐色に: a result
    dropped: [reference]              # 前章（三十五頁）を参照のこと
  - n: 6
    tasks:
      - [transfer, "T:紙"]            # ? 取る onto a paper that blots: the paper typed T by use (section 1)
      - [drain]                       # 油を切る (rule 6)
      - [serve, "F:キャベツ|キャベツの繊切り"]   # 添へる; 供する has no row
