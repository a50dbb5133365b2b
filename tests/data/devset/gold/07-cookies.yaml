id: 07-cookies
recipe: 07-cookies.txt
steps:
  - n: 1
    tasks:
      - [add, "A:バター|無塩バター", "U:耐熱ボウル|ボウル"]
      - [microwave, "E:電子レンジ", "S:20秒"]   # 電子レンジで加熱する; 柔らかくする is not an operation
  - n: 2
    tasks:
      - [add, "A:砂糖"]
      - [mix, "T:泡立て器", "S:よく"]            # 白っぽくなるまで is a state clause
  - n: 3
    tasks:
      - [add, "F:卵黄"]
      - [mix]                                   # 混ぜたら: temporal clause with an operation verb (rule 3)
      - [add, "F:薄力粉"]
      - [mix, "T:ゴムベラ", "S:さっくり"]
  - n: 4
    tasks:
      - [shape, "F:生地"]                        # まとめる
      - [wrap]                                  # ラップ (cling film) is none of the code types
      # judgement: 冷蔵庫 is coded E (a large appliance, like 電子レンジ)
      - [rest, "E:冷蔵庫", "S:30分"]
  - n: 5
    tasks:
      # 予熱する is heat; 予熱 is also the C word preheat (as 弱火にする gives [heat, C:low])
      - [heat, "E:オーブン", "C:preheat", "S:170度"]
  - n: 6
    tasks:
      - [shape, "F:生地"]                        # 丸める; 直径3cm is a size
      # judgement: 天板 (oven tray) is U, a container like バット
      - [transfer, "U:天板"]
  - n: 7
    tasks:
      - [bake, "E:オーブン", "S:170℃|170°C|170度", "S:15分"]
  - n: 8
    tasks:
      - [transfer, "U:天板", "E:オーブン"]
      - [rest]                                  # 冷ます
    dropped: [not-procedure, comment]           # 完成！; 冷めるとサクサクになります♪
