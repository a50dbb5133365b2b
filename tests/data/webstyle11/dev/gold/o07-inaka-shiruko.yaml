# Gold for o07-inaka-shiruko.txt (webstyle11, writer o: a transcription of a Showa cookbook; written and annotated blind
# from the spec; CC0-1.0). Red-bean soup with grilled rice cakes; old kana spelling kept.
id: o07-inaka-shiruko
recipe: o07-inaka-shiruko.txt
steps:
  - n: 1
    tasks:
      - [wash, "F:小豆", "S:よく"]
      - [marinate, "A:水", "S:一晩"]  # 浸して置く; たつぷりの: a quantity
  - n: 2
    tasks:
      - [add, "A:水"]                 # その水を捨て: 捨てる has no row
      - [heat]                        # 火にかける
      - [boil]                        # 煮立つたら
      # ? 茹で汁を捨てる (渋切り): 捨てる has no row, no drain task; the bracket gives no codes
  - n: 3
    tasks:
      - [add, "A:水"]                 # 再び: not S; 五合程: a quantity
      - [simmer, "C:low", "S:二時間|2時間", "S:気長に"]   # ? 気長に as S (manner); 潰れる位まで: a degree, no task
    dropped: [conditional]            # ? 水が減つたら差し水をすること: only if the water runs low
  - n: 4
    tasks:
      - [add, "A:砂糖", "S:三回|3回"] # 分ける has no row: its count on the add (rule 5)
      - [mix, "S:静かに"]             # その都度: not S
      - [simmer, "S:三十分|30分"]     # 更に: not S
  - n: 5
    excluded: comment                 # ? a hypothetical 〜と (加へると…引締まる), as webstyle10 read such lines
  - n: 6
    tasks:
      - [transfer, "U:網", "F:餅"]    # のせる; ? 網 typed U
      - [bake, "S:こんがりと|こんがり"]   # 両面を: no code
      - [add, "U:椀|お椀"]            # 入れる
      - [pour, "F:汁粉"]              # 熱い: an adjective; the dish itself as an intermediate product
  - n: 7
    excluded: conditional             # 好みによつて加減: an option
