# Gold for q05-potato-salad.html (webstyle9, writer q: a Q&A forum answer describing a procedure in prose; written
# and annotated blind from the spec; CC0-1.0). HTML with JSON-LD in an @graph (a QAPage and the Recipe); HowToSteps
# with `text` only; the question, the answers and the HTML body are not annotated.
id: q05-potato-salad
recipe: q05-potato-salad.html
steps:
  - n: 1
    tasks:
      - [wash, "F:じゃがいも", "S:よく"]   # 皮ごと: no code
      - [add, "A:水", "E:鍋"]         # ? 水から鍋に入れる (starting in cold water): 水 coded as what goes in with the potatoes
      - [parboil, "C:medium"]
    dropped: [comment]                # a guide (〜が目安です)
  - n: 2
    tasks:
      - [peel, "T:布巾"]              # ? 布巾で持って: 持つ has no row, the cloth used to hold typed T (section 1) attaches to peel (rule 5); 熱いうちに: a state
      - [add, "U:ボウル"]
      - [crush, "T:マッシャー"]       # つぶす; ? マッシャー typed T
    dropped: [comment]                # the answerer's taste
  - n: 3
    tasks:
      - [sprinkle, "A:酢", "A:塩", "A:こしょう"]   # ふる
      - [season]                      # 下味をつける
      - [rest]                        # 冷ます; そのまま: no code
    dropped: [comment]                # a reason (冷めてから味をつけると: hypothetical)
  - n: 4
    tasks:
      - [cut, "F:きゅうり"]           # 薄い輪切り: a shape
      - [knead, "A:塩"]               # ? 塩もみする: 揉む with salt, the salt (not an ingredient line of its own) coded A
      - [rest, "S:10分"]              # おく with a duration
      - [drain]                       # 水気をしぼる
      - [cut, "F:玉ねぎ"]
      - [marinate, "A:水"]            # さらす
      - [wipe, "T:キッチンペーパー"]  # 水気をふき取る (rule 6: what is removed is not coded)
  - n: 5
    tasks:
      - [cut, "F:ハム"]               # 1cm角: a size
      - [cut, "F:ゆで卵"]             # 刻む; 粗く: not S
  - n: 6
    tasks:
      - [rest, "F:じゃがいも", "S:完全に"]   # ? 冷めたら: an intransitive temporal clause (rule 14), a task again after steps 4-5 (rule 13); 完全に as S (webstyle8 NOTES 16)
      - [add, "F:きゅうり", "F:玉ねぎ", "F:ハム", "F:ゆで卵", "A:マヨネーズ"]
      - [mix, "T:ゴムべら", "S:さっくり"]   # 和える
  - n: 7
    dropped: [conditional, comment, comment]   # 味をみて、足りなければ…調えて (tasting, then an option); 冷やすと…なじみます (advice); ちなみに…
