# Gold for t05-crepe.txt (webstyle4, writer t: terse; written and annotated blind from the spec; CC0-1.0).
id: t05-crepe
recipe: t05-crepe.txt
steps:
  - n: 1
    tasks:
      - [add, "U:ボウル|ボール", "F:薄力粉", "A:砂糖"]
      - [mix, "T:泡立て器"]
  - n: 2
    tasks:
      - [crack, "F:卵"]
      - [add, "F:牛乳", "S:少しずつ"]
      - [mix]
  - n: 3
    tasks:
      - [add, "A:溶かしバター|バター"]   # melted butter is butter: A
      - [mix]
      - [cover, "U:ラップ"]
      - [rest, "E:冷蔵庫", "S:30分"]    # 休ませる is rest
  - n: 4
    tasks:
      - [heat, "E:フライパン", "C:medium"]
      - [spread, "T:キッチンペーパー", "A:サラダ油", "S:薄く"]   # a paper used in the hand is T (section 1)
  - n: 5
    tasks:
      - [pour, "F:生地", "T:お玉"]      # ? the ladle named in the measure お玉1杯分 is the tool that pours (NOTES 12)
      # turning the pan (回す) is not in the table: its E attaches to the next task (rule 5)
      - [transfer, "E:フライパン", "S:薄く"]   # ? spread-out verb 広げる is transfer; 薄く is the degree, as on a coating
  - n: 6
    tasks:
      # the edges-dry clause is a state clause; lifting (持ち上げる) is not in the table: its tool attaches to the next task
      - [flip, "T:竹串"]
      - [bake, "S:10秒"]
  - n: 7
    tasks:
      - [transfer, "U:皿"]
      - [bake, "F:生地"]   # ? "bake the rest the same way": one bake on the batter; 残り is a quantity (NOTES 12)
  - n: 8
    tasks:
      - [cut, "F:バナナ"]
      - [transfer, "F:クレープ", "F:ホイップクリーム", "F:バナナ"]   # the crêpe is a destination food (rule 5), an intermediate product
      - [wrap]
      - [pour, "A:チョコレートソース"]   # a sauce is A
