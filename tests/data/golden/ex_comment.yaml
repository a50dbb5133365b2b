# a remark about the dish is a comment: dropped from a kept step, or the whole step excluded
rule: "2 exclusion comment"
recipe: |
  ほうれん草のごま和え
  [ingredients]
  ほうれん草 1束
  すりごま 大さじ2
  醤油 小さじ2
  [steps]
  1. ほうれん草を茹でて水気を絞り、3cm長さに切る。
  2. すりごまと醤油で和える。お弁当のおかずにもおすすめです。
  3. 冷蔵庫で2日ほど保存できます。
expect:
  - n: 1
    tasks:
      - [parboil, "F:ほうれん草"]
      - [drain]
      - [cut]
  - n: 2
    tasks:
      - [mix, "F:すりごま", "A:醤油"]
    dropped: [comment]
  - n: 3
    excluded: comment
