# explanations are no instructions: a nominalised operation (〜のがコツ), 〜ほど, 〜ことで, results (仕上がります);
# an alternative (〜場合は) runs on over the sentence that continues it (その際は); contingencies (〜てしまったら)
rule: "3a.8 remarks, explanations and alternatives over several sentences"
recipe: |
  鶏のから揚げ
  [ingredients]
  鶏もも肉 1枚
  片栗粉 大さじ3
  しょうゆ 大さじ1
  サラダ油 適量
  [steps]
  1. 鶏肉は一口大に切り、しょうゆをもみ込む。しょうゆをもみ込むことで、肉がしっとり仕上がります。
  2. 片栗粉をまぶす。粉をまぶすのは、衣をカリッとさせるためです。
  3. フライパンにサラダ油を熱し、鶏肉を並べて焼く。あまり触らずに焼くのが、きれいに仕上げるコツです。
  4. 一度に並ばない場合は、2回に分けて焼く。その際は、1回目をバットに取り出しておく。
  5. 衣がはがれてしまったら、片栗粉を少し足してまぶす。
expect:
  - n: 1
    tasks:
      - [cut, "F:鶏肉|鶏もも肉"]
      - [knead, "A:しょうゆ"]
    dropped: [comment]
  - n: 2
    tasks:
      - [sprinkle, "F:片栗粉"]
    dropped: [comment]
  - n: 3
    tasks:
      - [heat, "E:フライパン", "A:サラダ油"]
      - [transfer, "F:鶏肉|鶏もも肉"]
      - [bake]
    dropped: [comment]
  - n: 4
    excluded: conditional
  - n: 5
    excluded: conditional
