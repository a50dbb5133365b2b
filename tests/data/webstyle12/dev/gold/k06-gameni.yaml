# Gold for k06-gameni.txt (webstyle12, writer k: here a 博多弁 food blogger; written and annotated blind from the spec;
# CC0-1.0). Recipe data, steps `(1)`; group 【煮汁】 ended by a blank line; the particle ば (= を) of the dialect.
id: k06-gameni
recipe: k06-gameni.txt
steps:
  - n: 1
    tasks:
      - [marinate, "F:干ししいたけ", "A:水"]   # ? 水につける read as 浸ける/漬ける; 前の晩から not S (webstyle11); 戻す no task
    dropped: [comment]
  - n: 2
    tasks:
      - [cut, "F:鶏肉|鶏もも肉"]      # ひと口大: a size; a parallel construction (rule 4)
      - [cut, "F:ごぼう", "F:れんこん"]   # ? one clause naming two foods: one task (t03 6)
      - [marinate, "A:酢水"]          # さらす
      - [cut, "F:にんじん"]           # にんじんも乱切り: the verb elided
      - [peel, "F:里芋"]
      - [cut]                         # 半分に: a size
  - n: 3
    tasks:
      - [cut, "F:こんにゃく", "T:スプーン"]   # ちぎる (as puripuri-3 1)
      - [parboil, "S:2分"]            # 下茹でする; アク抜きする has no row
  - n: 4
    tasks:
      - [heat, "E:鍋", "A:油|サラダ油"]   # 油を熱する
      - [stir_fry, "F:鶏肉|鶏もも肉"]   # ? 焼くごと (= 焼くように): a simile, no bake task; 皮目から: no code
      - [add, "F:ごぼう", "F:れんこん", "F:にんじん", "F:こんにゃく", "F:しいたけ|干ししいたけ"]   # 色が変わったら: a state
      - [stir_fry]                    # 油が回るまで: a state
  - n: 5
    tasks:
      - [add, "F:しいたけの戻し汁|戻し汁", "A:砂糖", "A:醤油", "A:みりん", "A:酒"]   # 【煮汁】: the group's members; 戻し汁 typed F (t02 3)
      - [boil]                        # 煮立ったら (rule 3)
      - [skim]                        # アクば取る
  - n: 6
    tasks:
      - [add, "F:里芋"]
      - [cover]                       # ? 落とし蓋をする (t02 4)
      - [simmer, "C:medium", "S:20分", "S:コトコト"]
    dropped: [comment]                # a hypothetical tip (天地返しする has no row)
  - n: 7
    tasks:
      - [cover]                       # 蓋を取る
      - [heat, "C:high"]              # 強火にする
      - [simmer]                      # 煮からめる; ゆすりながら has no row (webstyle11 NOTES 8); 煮汁がなくなるまで: a state
  - n: 8
    tasks:
      - [parboil, "F:絹さや", "A:塩"] # ? 塩ゆでする read as 塩で茹でる
      - [cut]                         # 斜め半分に: a size
      - [transfer, "U:器", "F:がめ煮"]   # 器に盛ったがめ煮: a relative clause (rule 12)
      - [sprinkle, "F:がめ煮"]        # 散らす; the dish as destination (rule 5)
    dropped: [comment]
