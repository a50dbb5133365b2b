id: 04-tamagoyaki
recipe: 04-tamagoyaki.txt
# Full-width step numbers followed by U+3000.
steps:
  - n: 1
    tasks:
      - [crack, "U:ボウル", "F:卵"]
      - [mix, "T:菜箸", "S:よく"]   # 溶きほぐす
  - n: 2
    tasks:
      - [add, "A:砂糖", "A:醤油", "A:水"]
      - [mix, "S:よく"]
  - n: 3
    tasks:
      - [heat, "E:卵焼き器", "C:medium"]
      - [add, "A:サラダ油"]         # 油をひく; the bracketed alternative (なければごま油) gives no code (rule 1)
  - n: 4
    tasks:
      - [pour, "F:卵液"]            # 卵液 is an intermediate product (F); 1/3量 is a quantity
      - [wrap]                      # 巻く; 半熟になったら is a state clause
  - n: 5
    tasks:
      - [transfer, "F:卵"]          # 寄せる
      - [add, "A:油|サラダ油"]       # 空いた is a state verb, no task
      - [pour, "F:卵液"]
  - n: 6
    tasks:
      - [wrap]
      - [bake]
  - n: 7
    tasks:
      - [rest]                      # 粗熱が取れたら (rule 3)
      - [cut]
  - n: 8
    excluded: not-procedure
