# durations and temperatures are S; 1cm角 (cut size) is not
rule: "3a.7 S durations and temperatures"
recipe: |
  じゃがいものチーズ焼き
  [ingredients]
  じゃがいも 2個
  ベーコン 2枚
  ピザ用チーズ 30g
  [steps]
  1. じゃがいもを1cm角に切る。
  2. 耐熱皿にじゃがいもとベーコンを並べ、チーズをのせる。
  3. 200度のオーブンで15分焼く。
expect:
  - n: 1
    tasks:
      - [cut, "F:じゃがいも"]
  - n: 2
    tasks:
      - [transfer, "U:耐熱皿|耐熱容器", "F:じゃがいも", "F:ベーコン"]
      - [transfer, "F:チーズ|ピザ用チーズ"]
  - n: 3
    tasks:
      - [bake, "S:200度", "E:オーブン", "S:15分"]
