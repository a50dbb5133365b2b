# tasting (味をみる) inside a sentence gives no task; the rest is kept
rule: "3a.8 tasting gives no task"
recipe: |
  キャベツの塩昆布和え
  [ingredients]
  キャベツ 1/4個
  塩昆布 10g
  ごま油 小さじ1
  塩 少々
  [steps]
  1. キャベツをちぎってボウルに入れる。
  2. 塩昆布とごま油を加えて和え、味をみて塩で味を調える。
expect:
  - n: 1
    tasks:
      - [cut, "F:キャベツ"]
      - [add, "U:ボウル"]                          # the object is in the ちぎる clause: not filled in
  - n: 2
    tasks:
      - [add, "F:塩昆布", "A:ごま油"]
      - [mix]
      - [season, "A:塩"]
