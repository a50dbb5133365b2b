# Gold for o01-nishime.txt (webstyle11, writer o: an OCR transcription of a Showa household cookbook; written and
# annotated blind from the spec; CC0-1.0). Steps as blocks separated by blank lines (no numbers): a block may hold a
# broken line (step 4) and a page number (step 6); a bracketed caption alone as a block (step 7).
id: o01-nishime
recipe: o01-nishime.txt
steps:
  - n: 1
    tasks:
      - [marinate, "F:干椎茸|椎茸", "A:水"]   # 浸して置く: 置く an auxiliary (〜しておく), no task; ? 前の晩から: a span with no number, not S
      - [trim]                        # 石づきを除く
      - [cut]                         # 二つに: a size
    dropped: [comment]                # ? 取つて置く (keep aside): no listed verb in that sense
  - n: 2
    tasks:
      - [peel, "F:牛蒡|ごぼう"]       # ? 皮をこそげる (scrape the skin) read as peel (rule 15)
      - [cut]                         # 乱切りにする
      - [marinate, "A:水"]            # ? 水に放す read as さらす (rule 15); あくを抜く has no row
      - [cut, "F:人参|にんじん", "F:蓮根|れんこん"]
      - [marinate, "F:蓮根|れんこん", "A:酢水"]   # さらして置く; ? 酢水 typed A like 塩水
  - n: 3
    tasks:
      - [peel, "F:里芋"]
      - [knead, "A:塩"]               # もむ
      - [parboil]                     # ? 茹でこぼす (rule 4: the first verb); 一度: not S; 滑りを取る: the result of the parboil, no task
      - [cut, "F:蒟蒻|こんにゃく"]    # ちぎる; 手で: no code
      - [pour, "A:熱湯"]              # ? かけて置くがよい: 〜がよい is the old book's instruction, kept
  - n: 4
    tasks:
      - [heat, "E:鍋", "A:胡麻油|ごま油"]   # 少々: a quantity
      - [add, "F:鶏肉"]
      - [stir_fry]                    # 色の変るまで: a state; the sentence runs on across the broken line
      - [add, "F:牛蒡|ごぼう", "F:人参|にんじん", "F:蓮根|れんこん", "F:蒟蒻|こんにゃく"]
      - [stir_fry]                    # 炒め合はせる
  - n: 5
    tasks:
      - [pour, "A:出し汁|だし", "F:戻し汁|椎茸の戻し汁"]   # ? the soaking liquid typed F (a recipe's own liquid, like 煮汁)
      - [boil]                        # 煮立つたら
      - [skim, "S:丁寧に"]            # ? あくをすくひ取る: the compound read as アクを取る (webstyle10 アクをすくう)
  - n: 6
    tasks:
      - [add, "A:砂糖", "A:味醂|みりん"]
      - [cover]
      - [simmer, "C:medium", "S:十分|10分"]   # 十分程: ten minutes (not じゅうぶん); 程 not coded
      - [add, "A:醤油|しょうゆ"]
      - [simmer, "C:low", "S:二十分|20分"]   # 煮含める (rule 4: 煮る); 汁気の無くなるまで: a state
    dropped: [comment, comment]       # ? the page number 「— 四十二 —」 (an editorial line, rule 16); ゆする (shake the pan) has no row
  - n: 7
    excluded: comment                 # ? a bracketed caption alone (rule 1: it gives no codes)
  - n: 8
    tasks:
      - [transfer, "U:器"]            # ? 彩りよく: a result of arranging, not S
      - [parboil, "F:絹さや"]         # 茹でたの: a relative clause (rule 12)
      - [sprinkle, "F:絹さや"]        # ? 散らすもよし: an optional clause inside a sentence with another action, kept (rule 8)
