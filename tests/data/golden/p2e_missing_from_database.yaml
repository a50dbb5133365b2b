# foods and seasonings that a general database may lack are coded from the recipe's own list (F for foods and juices, A for sauces)
rule: "paper 2 database: words missing from the database"
recipe: |
  ズッキーニとビーツのエスニック炒め
  [ingredients]
  ズッキーニ 1本
  ビーツ 1/2個
  オリーブオイル 大さじ1
  ナンプラー 小さじ2
  レモン汁 小さじ1
  [steps]
  1. ズッキーニとビーツを1cm角に切る。
  2. フライパンにオリーブオイルを熱し、1を炒める。
  3. ナンプラーとレモン汁を回しかける。
expect:
  - n: 1
    tasks:
      - [cut, "F:ズッキーニ", "F:ビーツ"]
  - n: 2
    tasks:
      - [heat, "E:フライパン", "A:オリーブオイル"]
      - [stir_fry, "F:@1"]
  - n: 3
    tasks:
      - [pour, "A:ナンプラー", "F:レモン汁"]
