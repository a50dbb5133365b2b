# every verb of a て-form chain is a task; omitted objects are not filled in
rule: "3a.2 te-form chain"
recipe: |
  じゃがいもの下ごしらえ
  [ingredients]
  じゃがいも 2個
  [steps]
  1. じゃがいもを洗い、皮をむいて一口大に切り、水にさらす。
expect:
  - n: 1
    tasks:
      - [wash, "F:じゃがいも"]
      - [peel]
      - [cut]                  # 一口大 is a cut size, not S (rule 7)
      - [marinate, "A:水"]
