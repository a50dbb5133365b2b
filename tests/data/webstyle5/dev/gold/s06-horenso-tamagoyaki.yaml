# Gold for s06-horenso-tamagoyaki.txt (webstyle5, writer s: a city's 食育 page; written and annotated blind from the
# spec; CC0-1.0). Each line is a step.
id: s06-horenso-tamagoyaki
recipe: s06-horenso-tamagoyaki.txt
steps:
  - n: 1
    tasks:
      - [add, "A:塩", "A:お湯|湯"]   # relative clause 塩を少し入れたお湯 (rule 12); 少し is a quantity
      - [parboil, "F:ほうれん草", "A:お湯|湯", "S:さっと"]   # ? the relative clause's head noun is coded on the main verb's task too (rule 12), here as the boiling medium
      - [transfer, "A:冷水|水"]    # 冷水にとる
      - [drain]                    # しぼる
      - [cut]                      # 1cm長さ: size
  - n: 2
    tasks:
      - [crack, "U:ボウル|ボール", "F:卵"]
      - [add, "A:だし汁", "A:砂糖", "A:しょうゆ", "A:塩", "F:@1"]   # group 【A】, then the reference (NOTES 15)
      - [mix]
  - n: 3
    tasks:
      - [heat, "E:卵焼き器", "C:medium"]   # ? the rectangular omelette pan typed E as a frying pan (NOTES 14)
      - [add, "A:サラダ油", "S:うすく|薄く"]   # 油をひく is add; 薄く of oil spread thin is S (NOTES 13)
      - [pour, "F:@2|卵液"]        # 1/3量 is a quantity
  - n: 4
    tasks:
      # half-set clause: state
      - [wrap, "T:菜箸"]           # 巻く is wrap; 奥から手前に only locates
  - n: 5
    tasks:
      - [wrap, "F:卵"]             # ? relative clause 巻いた卵 recalls the roll just made and still gives its task (rule 12)
      - [transfer, "F:卵"]         # 寄せる
      - [add, "A:油|サラダ油"]     # 空いたところ only locates
      - [pour, "F:卵液"]           # 残り, 半量: quantities
      # lifting (持ち上げる) is no operation; its food is not coded
      - [pour, "F:卵液"]           # 流す
      - [wrap]                     # 同じように: no code
  - n: 6
    tasks:
      - [bake, "F:卵液"]           # ? 残りの卵液も同じように焼いて: one bake, not the procedure it repeats (NOTES 12)
      - [wrap]
      - [transfer, "U:まな板"]     # ? a cutting board typed U (NOTES 14)
      - [rest]                     # 粗熱を取る
  - n: 7
    tasks:
      - [cut]                      # 食べやすい大きさに: size
      - [transfer, "U:器"]
