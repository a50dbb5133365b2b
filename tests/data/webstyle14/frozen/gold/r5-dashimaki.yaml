# Gold for r5-dashimaki.txt (webstyle14, writer r: a 割烹 head chef's kitchen notes; written and annotated blind from
# the spec; CC0-1.0). Recipe data, `1.`.
id: r5-dashimaki
recipe: r5-dashimaki.txt
steps:
  - n: 1
    tasks:
      - [crack, "U:ボウル", "F:卵"]   # 割り入れる (rule 4)
      - [mix, "T:菜箸", "U:ボウル"]   # ? 溶く; つけたまま動かして: no rows, their T/U attach to the next task (rule 5); 白身を切るように: a simile, no cut task
    dropped: [comment]                # a negated instruction (泡立てないこと)
  - n: 2
    tasks:
      - [mix, "U:ボウル", "A:だし", "A:薄口醤油", "A:みりん", "A:塩"]   # 合わせる; 別の: not a code
      - [dissolve, "A:塩"]            # 溶かす
      - [add, "F:@1"]                 # 1に: the step's result as destination (rule 10)
      - [mix]
  - n: 3
    tasks:
      - [heat, "E:卵焼き器", "C:medium"]
      - [spread, "A:油|サラダ油", "T:キッチンペーパー", "S:薄く"]   # ? 油をなじませる: listed rest, plainly another sense here (spreading a film of oil): spread; 薄く of a coat is S
  - n: 4
    tasks:
      - [pour, "F:卵液"]              # 流し入れる; お玉1杯分: a quantity, not a tool
      - [transfer, "E:卵焼き器"]      # ? 全体に広げる: 広げる (transfer); 傾ける has no row, its E attaches to the next task (rule 5)
  - n: 5
    tasks:
      - [wrap, "T:菜箸"]              # 巻く; 表面が半熟のうちに: a state; 奥から手前へ: not codes
  - n: 6
    tasks:
      - [transfer, "F:卵"]            # 寄せる
      - [spread, "A:油|サラダ油"]     # ? as step 3
      - [pour, "F:卵液"]              # 再び: not S
      - [pour, "F:卵液"]              # ? 流し込む: the first verb 流す (pour); 持ち上げる has no row; 下にも: not a code
  - n: 7
    tasks:
      - [wrap]                        # 半熟になったら: a state
    dropped: [comment]                # ? これを…繰り返す: 繰り返す has no row; a sentence with no action (webstyle13 NOTES 8)
  - n: 8
    tasks:
      - [transfer, "U:巻きす"]        # ? 巻きすに取る: 取る into something; a bamboo mat read as U (a place things go, like まな板)
      - [shape]                       # 形を整える
      - [rest, "S:5分"]               # 置く for a time; 落ち着かせる: no row
  - n: 9
    tasks:
      - [cut]                         # 切り分ける
      - [transfer, "U:器"]
      - [serve, "F:大根おろし"]       # 添える
