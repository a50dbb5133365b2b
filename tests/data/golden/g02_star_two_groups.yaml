# ☆ and ★ are two groups; a group as destination (☆に漬ける) also expands
rule: "group marks ☆ and ★"
recipe: |
  鶏の竜田揚げ風
  [ingredients]
  鶏むね肉 1枚
  ☆醤油 大さじ1
  ☆酒 大さじ1
  ☆みりん 小さじ1
  ★片栗粉 大さじ3
  ★小麦粉 大さじ1
  サラダ油 適量
  [steps]
  1. 鶏むね肉を一口大に切り、☆に15分漬ける。
  2. ★を合わせて1にまぶす。
  3. フライパンに多めのサラダ油を熱し、2を揚げ焼きにする。
expect:
  - n: 1
    tasks:
      - [cut, "F:鶏むね肉"]
      - [marinate, "A:醤油", "A:酒", "A:みりん", "S:15分"]
  - n: 2
    tasks:
      - [mix, "F:片栗粉", "F:小麦粉"]
      - [sprinkle, "F:@1"]
  - n: 3
    tasks:
      - [heat, "E:フライパン", "A:サラダ油"]        # 多めの is a quantity, not S
      - [bake, "F:@2"]                              # 揚げ焼きにする is bake
