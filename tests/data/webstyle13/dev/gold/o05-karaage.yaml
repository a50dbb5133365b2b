# Gold for o05-karaage.txt (webstyle13, writer o: a Japanese blogger living abroad; written and annotated blind from
# the spec; CC0-1.0). Recipe data, steps `1.`; temperatures in °F with ℃ in brackets.
id: o05-karaage
recipe: o05-karaage.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:鶏もも肉|鶏もも肉（chicken thighs）"]   # ? 切り落とす (rule 4: 切る); 皮と脂: the parts cut off, not coded
      - [cut]                         # 一口大: a size
  - n: 2
    tasks:
      - [add, "U:ジップロック", "F:鶏肉|鶏もも肉", "A:醤油", "A:酒", "F:おろしにんにく", "F:おろし生姜"]   # ? a zipper bag typed U; grated fresh F
      - [knead, "U:袋", "S:よく"]     # ? 揉み込む (rule 4); 袋の上から: the bag coded on its clause
  - n: 3
    tasks:
      - [marinate, "E:冷蔵庫", "S:30分以上|30分"]   # ? 30分以上 as one duration code
    dropped: [comment]                # 置いても大丈夫: advice
  - n: 4
    tasks:
      - [drain, "S:軽く"]             # 汁気を切る; 汁気 not coded (rule 6)
      - [add, "F:卵"]
      - [mix]
  - n: 5
    tasks:
      - [add, "U:バット", "F:コーンスターチ", "F:all-purpose flour|薄力粉|薄力粉（all-purpose flour）"]
      - [mix]
      - [sprinkle, "F:鶏肉|鶏もも肉"] # まぶす; 鶏肉に: a destination food
  - n: 6
    tasks:
      - [add, "E:ダッチオーブン", "A:揚げ油|揚げ油（canola oil）"]   # ? a Dutch oven typed E (a pot); 2インチの深さまで: a quantity
      - [heat, "T:温度計", "S:340°F|170℃"]   # ? 温度計を見ながら: 見る has no row, its tool attaches to the next task (rule 5)
  - n: 7
    tasks:
      - [add, "F:鶏肉|鶏もも肉"]
      - [deep_fry, "S:4分"]
      - [transfer]                    # 取り出す; いったん: not S
      - [rest, "S:4分"]               # 休ませる
  - n: 8
    tasks:
      - [heat, "A:油|揚げ油", "S:375°F|190℃"]   # ? 油を…に上げる: raising the oil's heat (webstyle12 NOTES 12)
      - [add, "F:鶏肉|鶏もも肉"]      # 戻し入れる
      - [deep_fry, "S:1分"]
  - n: 9
    tasks:
      - [transfer, "T:ペーパータオル", "U:バット"]   # ? 敷いたバット (rule 12); a paper towel that blots is T (section 1)
      - [transfer, "U:バット"]        # 取り出す
      - [drain]                       # 油を切る
    dropped: [comment]
