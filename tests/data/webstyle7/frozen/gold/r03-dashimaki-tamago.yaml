# Gold for r03-dashimaki-tamago.txt (webstyle7, writer r: a restaurant chef's column; written and annotated blind
# from the spec; CC0-1.0). Steps are blocks numbered 「1.」; group (a) a header alone on a line, ended by a blank line.
id: r03-dashimaki-tamago
recipe: r03-dashimaki-tamago.txt
steps:
  - n: 1
    tasks:
      - [rest, "A:だし"]            # 冷ます
    dropped: [comment]              # 〜と…ので、…使ってください: advice; 使う has no row
  - n: 2
    tasks:
      - [crack, "U:ボウル|ボール", "F:卵"]   # 割り入れる
      - [mix, "T:菜箸", "U:ボウル|ボール"]   # ? 溶く; つける/動かす have no row, their tool and container attach to the next task (rule 5); 切るようにして: a simile
    dropped: [comment]              # warning; 泡立てる is hypothetical or negated
  - n: 3
    tasks:
      - [add, "A:だし", "A:薄口しょうゆ|しょうゆ", "A:みりん", "A:塩"]   # group (a)
      - [mix]                       # 混ぜ合わせる
      - [drain, "U:ざる|ザル"]      # 漉す; 一度: not S; 卵液にする: にする no row
  - n: 4
    tasks:
      - [heat, "E:卵焼き器", "C:medium"]   # ? 卵焼き器 typed E (a pan on the heater)
      - [add, "A:サラダ油"]         # 油をひく
      - [spread, "T:キッチンペーパー", "S:薄く"]   # ? oil made to coat thinly with paper: read as 塗り広げる (NOTES 9a), not rest; paper in the hand is T (section 1)
  - n: 5
    excluded: no-cooking            # ? a temperature test (drop batter, listen), read like tasting (webstyle6 NOTES 7)
  - n: 6
    tasks:
      - [pour, "F:卵液"]            # 流し入れる; 1/3量: quantity
      - [transfer]                  # 広げる; 全体に: no code
      - [crush, "T:菜箸"]           # つぶす; 泡 is no food
  - n: 7
    tasks:
      # 半熟のうちに: a state
      - [wrap]                      # 巻く
      - [transfer, "F:卵"]          # ? 巻いた卵: the relative clause restates the wrap just instructed (rule 2a), its head coded on the main task (NOTES)
  - n: 8
    tasks:
      - [add, "A:油|サラダ油", "S:薄く"]   # ? 油をひく; 薄く as degree; 空いたところ: a place, no code
      - [pour, "F:卵液"]            # 残りの…半量: quantity
      - [wrap, "F:卵"]              # ? 巻いた卵 after another operation: a relative clause task again (rules 2, 12); 持ち上げる has no row
      - [pour, "F:卵液"]            # 流す; 下にも: a place
  - n: 9
    tasks:
      - [wrap]                      # 同様に: not S; 繰り返す has no row
  - n: 10
    tasks:
      - [transfer, "U:巻きす"]      # ? 取る (into something); a bamboo mat typed U
      - [shape]                     # 形を整える
      - [rest, "S:5分"]
  - n: 11
    tasks:
      - [cut]                       # 食べやすく: a size
      - [transfer, "U:器"]
      - [serve, "F:大根おろし"]
