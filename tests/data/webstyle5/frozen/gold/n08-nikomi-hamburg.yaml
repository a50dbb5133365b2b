# Gold for n08-nikomi-hamburg.txt (webstyle5, writer n: food blogger; written and annotated blind from the spec; CC0-1.0).
# Steps are blocks separated by blank lines; each line of a block ends a sentence.
id: n08-nikomi-hamburg
recipe: n08-nikomi-hamburg.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:玉ねぎ"]
      - [add, "U:耐熱容器|容器"]
      - [cover, "U:ラップ"]
      - [microwave, "E:電子レンジ", "S:2分"]
      - [rest]                     # 冷ます; そのまま no code
    dropped: [comment]             # 〜と…なります remark with an aside
  - n: 2
    tasks:
      - [marinate, "F:パン粉", "F:牛乳"]   # ひたす (浸す); milk is F (section 1)
      - [trim, "F:しめじ"]         # 石づきを取る
      - [mix]                      # ほぐす
  - n: 3
    tasks:
      - [add, "U:ボウル|ボール", "F:ひき肉|合いびき肉", "A:塩"]
      - [knead, "S:しっかり"]      # 練り混ぜる: the first verb (練る) decides (rule 4); the sticky-until clause is a state clause
      - [add, "F:@1|玉ねぎ", "F:@2|パン粉"]   # each reference names its own food (rule 10)
      - [add, "F:卵", "A:こしょう", "A:ナツメグ"]   # a dried spice is A
      - [mix, "S:よく"]
  - n: 4
    tasks:
      # ? 4等分にする (divide into four) has no cut verb and no 〜切り noun: no task (NOTES 9); 空気を抜く and くぼませる are no operations
      - [shape]                    # 小判形に整える is 形を整える; the shape is not S
  - n: 5
    tasks:
      - [heat, "E:フライパン", "A:サラダ油", "C:medium"]
      - [transfer, "F:@4"]         # 並べる
      - [bake, "S:2分"]
      # browned clause restates the bake (rule 2a)
      - [flip]                     # 裏返す
      - [bake, "S:1分"]
  - n: 6
    tasks:
      - [wipe, "E:フライパン", "T:キッチンペーパー"]   # ? the pan whose fat is wiped is coded as the place; 脂 is not coded (rule 6)
      - [add, "A:水", "A:ケチャップ", "A:ウスターソース", "A:砂糖", "F:しめじ"]   # group 【A】 then the food
      - [boil]
      - [cover]
      - [simmer, "C:low", "S:10分"]
    dropped: [comment]             # ? a tip worded 〜と…しみます, though it names the flip verb (NOTES 5)
  - n: 7
    tasks:
      - [cover]                    # lid off
      - [add, "A:バター"]
      - [dissolve]                 # 溶かしながら (rule 2)
      - [simmer, "F:ソース"]       # an intermediate product is F
    dropped: [conditional]         # 〜すぎたら…足して
  - n: 8
    tasks:
      - [transfer, "U:器"]
      - [pour, "E:フライパン", "F:ソース"]   # ? the pan in the non-operation relative clause (残った) attaches to the next task (rule 5); たっぷり is a quantity
    dropped: [conditional]         # ★ note with 〜場合は (NOTES 6)
